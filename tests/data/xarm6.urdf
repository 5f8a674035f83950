<robot name="xarm6">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <link name="flange"/>
  <joint name="joint1" type="revolute"><parent link="base_link"/><child link="link1"/><origin xyz="0 0 0" rpy="0 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.26700000000000002" rpy="-1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.053500370302134378 -0.28450201167325706 0" rpy="0 -0 -1.3849179"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0.014322767249036333 0.076165007308671165 0" rpy="-1.5707963267948966 -0 1.3849179"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0 0 0.34250000000000003" rpy="1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="joint6" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0.075999999999999998 0 0" rpy="-1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>
  <joint name="flange" type="fixed"><parent link="link6"/><child link="flange"/><origin xyz="0 0 0.097000000000000003" rpy="0 -0 0"/></joint>
</robot>
