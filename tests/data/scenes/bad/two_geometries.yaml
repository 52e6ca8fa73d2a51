objects:
  - name: b1
    box: [1, 1, 1]
    sphere: 0.5
# expect: 4:5: object `b1` has more than one geometry (`box` and `sphere`); give
