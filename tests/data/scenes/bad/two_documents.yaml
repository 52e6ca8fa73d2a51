objects: []
---
objects: []
# expect: 2:1: a file holds one YAML document; this is the second
