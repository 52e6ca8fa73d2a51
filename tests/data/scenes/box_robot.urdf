<?xml version="1.0"?>
<!-- One box link: the footprint radius of this robot is exactly
     hypot(0.1 + 0.5, 0.3) = sqrt(0.45). -->
<robot name="box_robot">
  <link name="base">
    <collision>
      <origin xyz="0.1 0 0.2" rpy="0 0 0"/>
      <geometry><box size="1.0 0.6 0.4"/></geometry>
    </collision>
  </link>
</robot>
