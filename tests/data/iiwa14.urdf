<robot name="iiwa14">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <link name="link7"/>
  <link name="flange"/>
  <joint name="joint1" type="revolute"><parent link="base_link"/><child link="link1"/><origin xyz="0 0 0" rpy="0 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.35999999999999999" rpy="-1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0 0 0" rpy="1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0 0 0.41999999999999998" rpy="1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0 0 0" rpy="-1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint6" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0 0 0.40000000000000002" rpy="-1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint7" type="revolute"><parent link="link6"/><child link="link7"/><origin xyz="0 0 0" rpy="1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="flange" type="fixed"><parent link="link7"/><child link="flange"/><origin xyz="0 0 0.126" rpy="0 -0 0"/></joint>
</robot>
