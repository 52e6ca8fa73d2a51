robots:
  - name: iiwa
    urdf: ../../../../projects/models/kuka_iiwa7/iiwa7.urdf
    allowed_collisions: bad.acm.yaml
  - name: iiwa2
    urdf: ../../../../projects/models/kuka_iiwa7/iiwa7.urdf
    allowed_collisions: no_such.acm.yaml
# expect: bad.acm.yaml:8:1: unknown key `colour` in allowed-collision file; allowed keys: robot,
# expect: bad.acm.yaml:3:19: robot `iiwa7` has no link `iiwa_link_99`
# expect: bad.acm.yaml:4:5: a pair needs two different links, got `iiwa_link_1` twice
# expect: bad.acm.yaml:5:32: unknown reason `sometimes`; allowed: adjacent, default, never, always, user
# expect: bad.acm.yaml:6:5: element 4 of `pairs` must be [link, link, reason], got a list of 1
# expect: 4:25: of `iiwa` has errors

