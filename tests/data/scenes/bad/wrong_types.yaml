robots: {name: iiwa}
objects:
  - name: [b1]
    box: [1, 2]
  - name: b2
    pose: {xyz: abc}
    sphere: "0.5"
  - name: b3
    movable: maybe
    box: {x: 1}
  - name: b4
    pose: {xyz: [0, 0, 0], rpy: [0, 0, 0, 0]}
    cylinder: [0.1, 0.2]
locations: [home]
regions:
  r1: {min: [0, 0], max: [1, 1, one]}
map: [a, b]
# expect: 1:9: `robots` must be a list of robots, got a mapping
# expect: 3:11: `name` must be a string, got a list of 1
# expect: 4:10: `box` must be a list of 3 positive numbers, got a list of 2
# expect: 6:17: `xyz` must be a list of 3 numbers, got `abc`
# expect: 7:13: `sphere` must be a number, got the string `0.5`
# expect: 9:14: `movable` must be true or false, got `maybe`
# expect: 10:10: `box` must be a list of 3 positive numbers, got a mapping
# expect: 12:33: `rpy` must be a list of 3 numbers, got a list of 4
# expect: 13:15: `cylinder` must be a mapping, got a list of 2
# expect: 14:12: `locations` must be a mapping, got a list of 1
# expect: 16:13: `min` must be a list of 3 numbers, got a list of 2
# expect: 16:33: element 3 of `max` must be a number, got `one`
# expect: 17:6: `map` must be a string, got a list of 2
