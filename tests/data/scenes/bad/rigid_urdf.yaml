objects:
  - name: door
    urdf: ../../../../projects/models/furniture/bullet_door/door.urdf
# expect: 3:11: has 1 movable joint (joint_baseLink_childA); an object is rigid, use articulated: for furniture with joints
