map: ../maps/no_such_map.yaml
# expect: ../maps/no_such_map.yaml: cannot open map file
# expect: 1:6: could not be loaded: 
# expect: 1:6: no_such_map.yaml: cannot open map file
