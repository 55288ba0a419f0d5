<?xml version="1.0"?>
<!-- KUKA LWR IV+ as URDF, for tauguard's URDF path and its tests.
     Geometry and inertia: kuka-isir/rtt_lwr lwr_description/urdf/lwr.urdf.xacro at commit
     2498cb6c1708ba8322fadc53e749636d8884f596 (SolidWorks CAD values, CeCILL-C), as
     transcribed in shared/reference/robots/lwr4.yaml (ISIR_CAD_urdf); numbers only.
     Limits: position, velocity and effort as in robots/lwr4.yaml. The flange and tool
     frames are fixed joints, merged by tauguard into link 7. Acceleration limits are not a
     URDF concept: robots/lwr4_urdf_overrides.yaml gives them. -->
<robot name="lwr4_urdf">
  <link name="lwr_base_link">
    <inertial>
      <origin xyz="-0.000638499331014356 5.02538509694617e-06 0.0482289968116927" rpy="0 0 0"/>
      <mass value="1.21032454350876"/>
      <inertia ixx="0.00262560565710656" ixy="-5.2754950052563e-07" ixz="3.77940202490646e-05"
               iyy="0.00280724642508563" iyz="-2.56972470148208e-07" izz="0.00306998250407766"/>
    </inertial>
  </link>
  <joint name="A1" type="revolute">
    <parent link="lwr_base_link"/>
    <child link="lwr_1_link"/>
    <origin xyz="0 0 0.102" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.9198621771937625" effort="176"/>
  </joint>
  <link name="lwr_1_link">
    <inertial>
      <origin xyz="-6.33965437334127e-08 0.0233273473346096 0.118146290406178" rpy="0 0 0"/>
      <mass value="2.30339938771869"/>
      <inertia ixx="0.0156081163626041" ixy="5.97319920503909e-08" ixz="-1.64780770629425e-07" iyy="0.0153467542173805" iyz="0.00319168949093809" izz="0.00440736079943446"/>
    </inertial>
  </link>
  <joint name="A2" type="revolute">
    <parent link="lwr_1_link"/>
    <child link="lwr_2_link"/>
    <origin xyz="0 0 0.2085" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.9198621771937625" effort="176"/>
  </joint>
  <link name="lwr_2_link">
    <inertial>
      <origin xyz="1.26774962153076e-06 -0.032746486541291 0.0736556727355962" rpy="0 0 0"/>
      <mass value="2.30343543179071"/>
      <inertia ixx="0.0142348526057094" ixy="-3.73763310100809e-08" ixz="1.70703603169075e-07" iyy="0.0141319978448755" iyz="0.00228090337255746" izz="0.00424792208583136"/>
    </inertial>
  </link>
  <joint name="E1" type="revolute">
    <parent link="lwr_2_link"/>
    <child link="lwr_3_link"/>
    <origin xyz="0 0 0.1915" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="2.234021442552742" effort="100"/>
  </joint>
  <link name="lwr_3_link">
    <inertial>
      <origin xyz="-1.40921289121243e-06 -0.0233297626126898 0.11815047247629" rpy="0 0 0"/>
      <mass value="2.30342143971329"/>
      <inertia ixx="0.0156098024078732" ixy="4.75479645197283e-08" ixz="1.17852233217589e-07" iyy="0.0153476851366831" iyz="-0.00319215869825882" izz="0.0044071430916942"/>
    </inertial>
  </link>
  <joint name="A3" type="revolute">
    <parent link="lwr_3_link"/>
    <child link="lwr_4_link"/>
    <origin xyz="0 0 0.2085" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="2.234021442552742" effort="100"/>
  </joint>
  <link name="lwr_4_link">
    <inertial>
      <origin xyz="1.12239473548659e-07 0.0327442387470235 0.073658815701594" rpy="0 0 0"/>
      <mass value="2.30343586527606"/>
      <inertia ixx="0.0142336552604204" ixy="-5.89296043886227e-08" ixz="-1.568273589226e-07" iyy="0.0141315528954361" iyz="-0.00228056254422505" izz="0.00424816761410708"/>
    </inertial>
  </link>
  <joint name="A4" type="revolute">
    <parent link="lwr_4_link"/>
    <child link="lwr_5_link"/>
    <origin xyz="0 0 0.1915" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="3.560471674068432" effort="100"/>
  </joint>
  <link name="lwr_5_link">
    <inertial>
      <origin xyz="-6.00824789920296e-07 0.0207751869661564 0.0862053948486382" rpy="0 0 0"/>
      <mass value="1.60059828363332"/>
      <inertia ixx="0.00880806620496216" ixy="1.22820321842462e-07" ixz="-5.66844221164893e-08" iyy="0.00813520145401624" iyz="0.00261443543508601" izz="0.00359712267754715"/>
    </inertial>
  </link>
  <joint name="A5" type="revolute">
    <parent link="lwr_5_link"/>
    <child link="lwr_6_link"/>
    <origin xyz="0 0 0.1985" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="3.211405823669566" effort="38"/>
  </joint>
  <link name="lwr_6_link">
    <inertial>
      <origin xyz="-2.64519244286276e-08 -0.00451753627467652 -0.00295324741635017" rpy="0 0 0"/>
      <mass value="1.49302436988808"/>
      <inertia ixx="0.00298541138330797" ixy="-3.97658663154265e-09" ixz="-1.71667243685877e-09" iyy="0.00299834927882566" iyz="-2.53647350791604e-05" izz="0.00323627047307316"/>
    </inertial>
  </link>
  <joint name="A6" type="revolute">
    <parent link="lwr_6_link"/>
    <child link="lwr_7_link"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="3.211405823669566" effort="38"/>
  </joint>
  <link name="lwr_7_link">
    <inertial>
      <origin xyz="0.0 0.0 -0.015814675599801" rpy="0 0 0"/>
      <mass value="0.108688241139613"/>
      <inertia ixx="4.17908737998876e-05" ixy="0.0" ixz="0.0" iyy="4.17908737998876e-05" iyz="0.0" izz="7.00756879151782e-05"/>
    </inertial>
  </link>
  <joint name="flange" type="fixed">
    <parent link="lwr_7_link"/>
    <child link="lwr_flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="lwr_flange"/>
  <joint name="tool" type="fixed">
    <parent link="lwr_flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.05" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="tool0"/>
</robot>
