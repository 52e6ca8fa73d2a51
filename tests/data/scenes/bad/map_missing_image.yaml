map: ../maps/missing_image.yaml
# expect: ../maps/missing_image.yaml:1:8: cannot open the map image
# expect: 1:6: missing_image.yaml:1:8: cannot open the map image
