objects:
  - name: b1
    box: [1, 1, 1
  - name: b2
# expect: 4:9: malformed YAML: end of sequence flow not found
