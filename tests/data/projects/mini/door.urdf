<?xml version="1.0"?>
<!-- project_test: a door frame post and a panel on a hinge, boxes only. -->
<robot name="mini_door">
  <link name="frame">
    <collision>
      <origin xyz="0 0 1" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 2"/></geometry>
    </collision>
  </link>
  <link name="panel">
    <collision>
      <origin xyz="0 0.4 1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.8 2"/></geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="frame"/>
    <child link="panel"/>
    <origin xyz="0 0.03 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2" effort="10" velocity="1"/>
  </joint>
</robot>
