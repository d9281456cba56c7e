<?xml version="1.0"?>
<!-- ABB IRB 910SC-3/0.65 SCARA, written for rapidvc; arm lengths and strokes published, flange height an estimate (see robots/README.md). -->
<robot name="irb910sc">
  <link name="base_link"/>
  <link name="link_1"/>
  <link name="link_2"/>
  <link name="link_3"/>
  <link name="link_4"/>
  <link name="tool0"/>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.443461" upper="2.443461" effort="0" velocity="7.243116"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.617994" upper="2.617994" effort="0" velocity="11.484266"/>
  </joint>
  <joint name="joint_3" type="prismatic">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.18" upper="0.0" effort="0" velocity="1.1"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.1915" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.981317" upper="6.981317" effort="0" velocity="41.887902"/>
  </joint>
  <joint name="joint_4-tool0" type="fixed">
    <parent link="link_4"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="3.141592653589793 0 0"/>
  </joint>
</robot>
