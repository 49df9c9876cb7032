<?xml version="1.0"?>
<robot name="openarm_bimanual">
  <material name="arm_white">
    <color rgba="0.92 0.92 0.93 1" />
  </material>
  <material name="arm_dark">
    <color rgba="0.25 0.25 0.28 1" />
  </material>
  <link name="world" />
  <link name="column">
    <inertial>
      <origin xyz="0 0 0.349" rpy="0 0 0" />
      <mass value="13.89" />
      <inertia ixx="0.57643963" ixy="0" ixz="0" iyy="0.57643963" iyz="0" izz="0.025002" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.339" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.06" length="0.678" />
      </geometry>
      <material name="arm_dark" />
    </visual>
    <collision>
      <origin xyz="0 0 0.339" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.06" length="0.678" />
      </geometry>
    </collision>
  </link>
  <joint name="column_fixed" type="fixed">
    <parent link="world" />
    <child link="column" />
  </joint>
  <link name="left_arm/base">
    <inertial>
      <origin xyz="0 0 0.03125" rpy="3.141592654 0 0" />
      <mass value="1.1432285" />
      <inertia ixx="0.002076109275" ixy="0" ixz="0" iyy="0.002076109275" iyz="0" izz="0.001044129254" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.03125" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.045" length="0.0625" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0.03125" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.045" length="0.0625" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0 0 0.0625" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="left_arm/mount" type="fixed">
    <origin xyz="0 0.031 0.698" rpy="-1.570796327 0 0" />
    <parent link="world" />
    <child link="left_arm/base" />
  </joint>
  <link name="left_arm/link1">
    <inertial>
      <origin xyz="-0.008840108368 0 0.01762147847" rpy="0 -0.467180692 0" />
      <mass value="1.1416685" />
      <inertia ixx="0.002116919981" ixy="0" ixz="0" iyy="0.002115836361" iyz="0" izz="0.00113965274" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04725" length="0.081" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04725" length="0.081" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.01505 0 0.03" rpy="0 -0.4649800532 0" />
      <geometry>
        <cylinder radius="0.045" length="0.06712682027" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="-0.01505 0 0.03" rpy="0 -0.4649800532 0" />
      <geometry>
        <cylinder radius="0.045" length="0.06712682027" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="-0.0301 0 0.06" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="left_arm/joint1" type="revolute">
    <origin xyz="0 0 0.0625" rpy="0 0 0" />
    <parent link="left_arm/base" />
    <child link="left_arm/link1" />
    <axis xyz="0 0 1" />
    <limit lower="-3.490659" upper="1.396263" effort="54" velocity="3" />
  </joint>
  <link name="left_arm/link2">
    <inertial>
      <origin xyz="0.009235976178 0 0.02032835288" rpy="0 0.4250895842 0" />
      <mass value="0.2775093" />
      <inertia ixx="0.0004842243333" ixy="0" ixz="0" iyy="0.0004834240754" iyz="0" izz="0.0002184734595" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -1.570796327 0" />
      <geometry>
        <cylinder radius="0.042" length="0.072" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -1.570796327 0" />
      <geometry>
        <cylinder radius="0.042" length="0.072" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.01505 0 0.033125" rpy="0 0.4264568932 0" />
      <geometry>
        <cylinder radius="0.04" length="0.07276724881" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0.01505 0 0.033125" rpy="0 0.4264568932 0" />
      <geometry>
        <cylinder radius="0.04" length="0.07276724881" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0.0301 0 0.06625" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="left_arm/joint2" type="revolute">
    <origin xyz="-0.0301 0 0.06" rpy="-1.570796327 0 0" />
    <parent link="left_arm/link1" />
    <child link="left_arm/link2" />
    <axis xyz="-1 0 0" />
    <limit lower="-3.3161253" upper="0.1745327" effort="54" velocity="3" />
  </joint>
  <link name="left_arm/link3">
    <inertial>
      <origin xyz="0 0.01143373964 0.05580753871" rpy="0 0.2022131473 1.570796327" />
      <mass value="1.0738633" />
      <inertia ixx="0.004809212425" ixy="0" ixz="0" iyy="0.00480910566" iyz="0" izz="0.0008514795314" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.042" length="0.072" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.042" length="0.072" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.01575 0.076875" rpy="-0.2020815612 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.1569436603" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0.01575 0.076875" rpy="-0.2020815612 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.1569436603" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0 0.0315 0.15375" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="left_arm/joint3" type="revolute">
    <origin xyz="0.0301 0 0.06625" rpy="0 0 0" />
    <parent link="left_arm/link2" />
    <child link="left_arm/link3" />
    <axis xyz="0 0 1" />
    <limit lower="-1.570796" upper="1.570796" effort="28" velocity="3" />
  </joint>
  <link name="left_arm/link4">
    <inertial>
      <origin xyz="0 -0.01050939542 0.03186181787" rpy="0 -0.318122385 1.570796327" />
      <mass value="1.3699337" />
      <inertia ixx="0.003253116786" ixy="0" ixz="0" iyy="0.003249777085" iyz="0" izz="0.0009752622201" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.570796327 0 0" />
      <geometry>
        <cylinder radius="0.0399" length="0.0684" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.570796327 0 0" />
      <geometry>
        <cylinder radius="0.0399" length="0.0684" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.01575 0.04775" rpy="0.3186059107 0 0" />
      <geometry>
        <cylinder radius="0.038" length="0.1005609268" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 -0.01575 0.04775" rpy="0.3186059107 0 0" />
      <geometry>
        <cylinder radius="0.038" length="0.1005609268" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.038" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0 -0.0315 0.0955" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.038" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="left_arm/joint4" type="revolute">
    <origin xyz="0 0.0315 0.15375" rpy="0 0 0" />
    <parent link="left_arm/link3" />
    <child link="left_arm/link4" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="2.443461" effort="28" velocity="3" />
  </joint>
  <link name="left_arm/link5">
    <inertial>
      <origin xyz="0.01337568317 0 0.04298052859" rpy="0 0.3019337242 0" />
      <mass value="0.5506588" />
      <inertia ixx="0.00167218986" ixy="0" ixz="0" iyy="0.00167209376" iyz="0" izz="0.0003341009488" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.03675" length="0.063" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.03675" length="0.063" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.01875 0 0.06025" rpy="0 0.3017031152 0" />
      <geometry>
        <cylinder radius="0.035" length="0.1262002377" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0.01875 0 0.06025" rpy="0 0.3017031152 0" />
      <geometry>
        <cylinder radius="0.035" length="0.1262002377" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.035" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0.0375 0 0.1205" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.035" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="left_arm/joint5" type="revolute">
    <origin xyz="0 -0.0315 0.0955" rpy="0 0 0" />
    <parent link="left_arm/link4" />
    <child link="left_arm/link5" />
    <axis xyz="0 0 1" />
    <limit lower="-1.570796" upper="1.570796" effort="10" velocity="4" />
  </joint>
  <link name="left_arm/link6">
    <inertial>
      <origin xyz="-0.01046229571 0 0" rpy="1.570796327 0 1.570796327" />
      <mass value="0.3540203" />
      <inertia ixx="0.0002799455654" ixy="0" ixz="0" iyy="0.0002799455654" iyz="0" izz="0.0001787046475" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.570796327 0" />
      <geometry>
        <cylinder radius="0.0336" length="0.0576" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.570796327 0" />
      <geometry>
        <cylinder radius="0.0336" length="0.0576" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.01875 0 0" rpy="0 -1.570796327 0" />
      <geometry>
        <cylinder radius="0.032" length="0.0375" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="-0.01875 0 0" rpy="0 -1.570796327 0" />
      <geometry>
        <cylinder radius="0.032" length="0.0375" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="-0.0375 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="left_arm/joint6" type="revolute">
    <origin xyz="0.0375 0 0.1205" rpy="0 0 0" />
    <parent link="left_arm/link5" />
    <child link="left_arm/link6" />
    <axis xyz="1 0 0" />
    <limit lower="-0.785398" upper="0.785398" effort="10" velocity="4" />
  </joint>
  <link name="left_arm/link7">
    <inertial>
      <origin xyz="0 -0.001557637843 0.03464878846" rpy="0 -0.04487465791 1.570796327" />
      <mass value="0.5499771" />
      <inertia ixx="0.001150097946" ixy="0" ixz="0" iyy="0.001149125105" iyz="0" izz="0.0002778535081" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0" />
      <geometry>
        <cylinder radius="0.0336" length="0.0576" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0" />
      <geometry>
        <cylinder radius="0.0336" length="0.0576" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.00225 0.05005" rpy="0.04492479757 0 0" />
      <geometry>
        <cylinder radius="0.032" length="0.1002010978" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 -0.00225 0.05005" rpy="0.04492479757 0 0" />
      <geometry>
        <cylinder radius="0.032" length="0.1002010978" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0 -0.0045 0.1001" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="left_arm/joint7" type="revolute">
    <origin xyz="-0.0375 0 0" rpy="0 0 0" />
    <parent link="left_arm/link6" />
    <child link="left_arm/link7" />
    <axis xyz="0 -1 0" />
    <limit lower="-1.570796" upper="1.570796" effort="10" velocity="4" />
  </joint>
  <link name="left_arm/flange" />
  <joint name="left_arm/flange_fixed" type="fixed">
    <origin xyz="0 -0.0045 0.1001" rpy="0 0 0" />
    <parent link="left_arm/link7" />
    <child link="left_arm/flange" />
  </joint>
  <material name="left_hand/rgba_16_17_19_100">
    <color rgba="0.16 0.17 0.19 1.0" />
  </material>
  <material name="left_hand/rgba_80_77_72_100">
    <color rgba="0.8 0.77 0.72 1.0" />
  </material>
  <material name="left_hand/rgba_22_23_25_100">
    <color rgba="0.22 0.23 0.25 1.0" />
  </material>
  <material name="left_hand/rgba_92_89_84_100">
    <color rgba="0.92 0.89 0.84 1.0" />
  </material>
  <material name="left_hand/rgba_86_55_52_100">
    <color rgba="0.86 0.55 0.52 1.0" />
  </material>
  <link name="left_hand/forearm">
    <inertial>
      <origin xyz="0.01 -0.05500000000000001 0.0021036585365853656" rpy="0.0 0.0 0.0" />
      <mass value="0.65" />
      <inertia ixx="0.00220913956041" ixy="0.0" ixz="0.0" iyy="0.000643915779918" iyz="0.0" izz="0.00232116849593" />
    </inertial>
    <visual name="forearm_visual_0_0">
      <geometry>
        <box size="0.084 0.19 0.066" />
      </geometry>
      <origin xyz="0.01 -0.055 0.0" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_16_17_19_100" />
    </visual>
    <visual name="forearm_visual_1_0">
      <geometry>
        <box size="0.076 0.18 0.005" />
      </geometry>
      <origin xyz="0.01 -0.055 0.0345" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <collision name="forearm_collision_0_0">
      <geometry>
        <box size="0.084 0.19 0.066" />
      </geometry>
      <origin xyz="0.01 -0.055 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="left_hand/tower">
    <inertial>
      <origin xyz="0.0 9.185571054235708e-19 0.019353167544935945" rpy="0.0 0.0 0.0" />
      <mass value="0.1857" />
      <inertia ixx="0.000108428569757" ixy="-2.16960741739e-21" ixz="7.05296610493e-38" iyy="6.18499512406e-05" iyz="5.0223980935e-22" izz="9.2709992042e-05" />
    </inertial>
    <visual name="tower_visual_0_0">
      <geometry>
        <box size="0.06 0.032 0.044" />
      </geometry>
      <origin xyz="0.0 0.0 0.011700000000000002" rpy="1.5707963267948966 6.123233995736766e-17 1.5707963267948966" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="tower_visual_1_0">
      <geometry>
        <box size="0.008 0.036 0.03" />
      </geometry>
      <origin xyz="1.7145055188062944e-18 0.028000000000000004 0.027700000000000002" rpy="1.5707963267948966 6.123233995736766e-17 1.5707963267948966" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="tower_visual_2_0">
      <geometry>
        <box size="0.008 0.036 0.03" />
      </geometry>
      <origin xyz="-1.7145055188062944e-18 -0.027999999999999997 0.027700000000000002" rpy="1.5707963267948966 6.123233995736766e-17 1.5707963267948966" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="tower_visual_3_0">
      <geometry>
        <cylinder radius="0.011" length="0.064" />
      </geometry>
      <origin xyz="0.0 1.734723475976807e-18 0.039999999999999994" rpy="1.5707963267948966 -0.0 0.0" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="tower_collision_0_0">
      <geometry>
        <box size="0.06 0.032 0.044" />
      </geometry>
      <origin xyz="0.0 0.0 0.011700000000000002" rpy="1.5707963267948966 6.123233995736766e-17 1.5707963267948966" />
    </collision>
  </link>
  <link name="left_hand/carpals">
    <inertial>
      <origin xyz="-0.003698482674834975 -0.002326934293434795 0.03954470605147617" rpy="0.0 0.0 0.0" />
      <mass value="0.1354" />
      <inertia ixx="6.04627168848e-05" ixy="2.65745989476e-07" ixz="3.68896113105e-07" iyy="0.000130216334133" iyz="-1.56559677014e-08" izz="8.29278540822e-05" />
    </inertial>
    <visual name="carpals_visual_0_0">
      <geometry>
        <box size="0.086 0.023 0.058" />
      </geometry>
      <origin xyz="-0.004 -0.001 0.038" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="carpals_visual_1_0">
      <geometry>
        <box size="0.08 0.004 0.052" />
      </geometry>
      <origin xyz="-0.004 -0.013 0.036" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="carpals_visual_2_0">
      <geometry>
        <cylinder radius="0.01" length="0.0682934843158555" />
      </geometry>
      <origin xyz="-0.004 -0.002 0.065" rpy="3.112303095324182 -1.4827889532671559 -3.141592653589793" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="carpals_visual_2_1">
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <origin xyz="0.030000000000000002 -0.003 0.068" rpy="3.112303095324182 -1.4827889532671559 -3.141592653589793" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="carpals_visual_2_2">
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <origin xyz="-0.038000000000000006 -0.001 0.062" rpy="3.112303095324182 -1.4827889532671559 -3.141592653589793" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="carpals_visual_3_0">
      <geometry>
        <box size="0.04 0.02 0.016" />
      </geometry>
      <origin xyz="0.0 -0.001 0.007" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <collision name="carpals_collision_0_0">
      <geometry>
        <box size="0.086 0.023 0.058" />
      </geometry>
      <origin xyz="-0.004 -0.001 0.038" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="left_hand/thumb_tp">
    <inertial>
      <origin xyz="0.00221155988283345 0.0 -0.0015252454721729441" rpy="0.0 0.0 0.0" />
      <mass value="0.008" />
      <inertia ixx="2.09896161722e-07" ixy="0.0" ixz="4.12059900438e-08" iyy="3.10647905057e-07" iyz="0.0" izz="3.27238789005e-07" />
    </inertial>
    <visual name="thumb_tp_visual_0_0">
      <geometry>
        <cylinder radius="0.0085" length="0.01" />
      </geometry>
      <origin xyz="0.0 0.0 -0.001" rpy="3.141592653589793 -0.0 3.141592653589793" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <visual name="thumb_tp_visual_1_0">
      <geometry>
        <cylinder radius="0.007" length="0.0089" />
      </geometry>
      <origin xyz="0.004 0.0 -0.00195" rpy="3.141592653589793 1.1171986306871249 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="thumb_tp_visual_1_1">
      <geometry>
        <sphere radius="0.007" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 1.1171986306871249 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="thumb_tp_visual_1_2">
      <geometry>
        <sphere radius="0.007" />
      </geometry>
      <origin xyz="0.008 0.0 -0.0039" rpy="3.141592653589793 1.1171986306871249 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
  </link>
  <link name="left_hand/thumb_ap">
    <inertial>
      <origin xyz="0.014000000000000002 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.007" />
      <inertia ixx="2.16851195876e-07" ixy="0.0" ixz="0.0" iyy="1.01164045704e-06" iyz="0.0" izz="1.01164045704e-06" />
    </inertial>
    <visual name="thumb_ap_visual_0_0">
      <geometry>
        <cylinder radius="0.0081" length="0.028" />
      </geometry>
      <origin xyz="0.014 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="thumb_ap_visual_0_1">
      <geometry>
        <sphere radius="0.0081" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="thumb_ap_visual_0_2">
      <geometry>
        <sphere radius="0.0081" />
      </geometry>
      <origin xyz="0.028 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <collision name="thumb_ap_collision_0_0">
      <geometry>
        <cylinder radius="0.0081" length="0.028" />
      </geometry>
      <origin xyz="0.014 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0" />
    </collision>
    <collision name="thumb_ap_collision_0_1">
      <geometry>
        <sphere radius="0.0081" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0" />
    </collision>
    <collision name="thumb_ap_collision_0_2">
      <geometry>
        <sphere radius="0.0081" />
      </geometry>
      <origin xyz="0.028 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0" />
    </collision>
  </link>
  <link name="left_hand/thumb_pp">
    <inertial>
      <origin xyz="-0.00043966971828799794 0.0 0.017930569014784067" rpy="0.0 0.0 0.0" />
      <mass value="0.0105" />
      <inertia ixx="2.02773302262e-06" ixy="0.0" ixz="3.33798428299e-08" iyy="2.01357249327e-06" iyz="0.0" izz="3.90776047676e-07" />
    </inertial>
    <visual name="thumb_pp_visual_0_0">
      <geometry>
        <cylinder radius="0.009" length="0.032015621187164243" />
      </geometry>
      <origin xyz="-0.0005 0.0 0.016" rpy="0.0 -0.031239833430268277 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_pp_visual_0_1">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.031239833430268277 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_pp_visual_0_2">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="-0.001 0.0 0.032" rpy="0.0 -0.031239833430268277 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_pp_visual_1_0">
      <geometry>
        <cylinder radius="0.0056" length="0.0156" />
      </geometry>
      <origin xyz="0.0 0.0 0.032" rpy="-1.5707963267948966 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="thumb_pp_collision_0_0">
      <geometry>
        <cylinder radius="0.009" length="0.032015621187164243" />
      </geometry>
      <origin xyz="-0.0005 0.0 0.016" rpy="0.0 -0.031239833430268277 0.0" />
    </collision>
    <collision name="thumb_pp_collision_0_1">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.031239833430268277 0.0" />
    </collision>
    <collision name="thumb_pp_collision_0_2">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="-0.001 0.0 0.032" rpy="0.0 -0.031239833430268277 0.0" />
    </collision>
  </link>
  <link name="left_hand/thumb_dp">
    <inertial>
      <origin xyz="0.000542427605690647 0.0 0.012346286953889616" rpy="0.0 0.0 0.0" />
      <mass value="0.0082" />
      <inertia ixx="9.4900122227e-07" ixy="0.0" ixz="-3.87133006714e-08" iyy="9.62156227353e-07" iyz="0.0" izz="3.00033379333e-07" />
    </inertial>
    <visual name="thumb_dp_visual_0_0">
      <geometry>
        <cylinder radius="0.009" length="0.0215" />
      </geometry>
      <origin xyz="0.0 0.0 0.01075" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_dp_visual_0_1">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_dp_visual_0_2">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0215" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_dp_visual_1_0">
      <geometry>
        <sphere radius="0.0072" />
      </geometry>
      <origin xyz="0.0035 0.0 0.02105" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_86_55_52_100" />
    </visual>
    <collision name="thumb_dp_collision_0_0">
      <geometry>
        <cylinder radius="0.009" length="0.0215" />
      </geometry>
      <origin xyz="0.0 0.0 0.01075" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="thumb_dp_collision_0_1">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="thumb_dp_collision_0_2">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0215" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="left_hand/index_ap">
    <inertial>
      <origin xyz="0.012160052773826395 0.0 -0.0006333360819701248" rpy="0.0 0.0 0.0" />
      <mass value="0.0046" />
      <inertia ixx="1.37297430478e-07" ixy="0.0" ixz="1.52272797307e-08" iyy="4.11906879759e-07" iyz="0.0" izz="4.28868113822e-07" />
    </inertial>
    <visual name="index_ap_visual_0_0">
      <geometry>
        <cylinder radius="0.0062" length="0.017" />
      </geometry>
      <origin xyz="0.0192 0.0 -0.001" rpy="-1.5707963267948966 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <visual name="index_ap_visual_1_0">
      <geometry>
        <cylinder radius="0.007789999999999999" length="0.019226024029944413" />
      </geometry>
      <origin xyz="0.0096 0.0 -0.0005" rpy="3.141592653589793 1.5187600119856803 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="index_ap_visual_1_1">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 1.5187600119856803 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="index_ap_visual_1_2">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="0.0192 0.0 -0.001" rpy="3.141592653589793 1.5187600119856803 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
  </link>
  <link name="left_hand/index_pp">
    <inertial>
      <origin xyz="-0.0008321488703598508 0.0 0.02052633880220965" rpy="0.0 0.0 0.0" />
      <mass value="0.0114" />
      <inertia ixx="2.77258961207e-06" ixy="0.0" ixz="9.32178401481e-08" iyy="2.75888327188e-06" iyz="0.0" izz="4.76995323379e-07" />
    </inertial>
    <visual name="index_pp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.03703039292257105" />
      </geometry>
      <origin xyz="-0.00075 0.0 0.0185" rpy="0.0 -0.04051835247834694 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_pp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.04051835247834694 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_pp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="-0.0015 0.0 0.037" rpy="0.0 -0.04051835247834694 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_pp_visual_1_0">
      <geometry>
        <cylinder radius="0.0058" length="0.0164" />
      </geometry>
      <origin xyz="-0.0015 0.0 0.037" rpy="-1.5707963267948966 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="index_pp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.03703039292257105" />
      </geometry>
      <origin xyz="-0.00075 0.0 0.0185" rpy="0.0 -0.04051835247834694 0.0" />
    </collision>
    <collision name="index_pp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.04051835247834694 0.0" />
    </collision>
    <collision name="index_pp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="-0.0015 0.0 0.037" rpy="0.0 -0.04051835247834694 0.0" />
    </collision>
  </link>
  <link name="left_hand/index_dp">
    <inertial>
      <origin xyz="0.0004286649544241326 0.0 0.01891166339326182" rpy="0.0 0.0 0.0" />
      <mass value="0.0468" />
      <inertia ixx="9.95699547672e-06" ixy="0.0" ixz="-2.89153438687e-07" iyy="1.00186111258e-05" iyz="0.0" izz="1.94620902066e-06" />
    </inertial>
    <visual name="index_dp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0338" />
      </geometry>
      <origin xyz="0.0 0.0 0.0169" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_dp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_dp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0338" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_dp_visual_1_0">
      <geometry>
        <sphere radius="0.0076" />
      </geometry>
      <origin xyz="0.0035 0.0 0.033325" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_86_55_52_100" />
    </visual>
    <collision name="index_dp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0338" />
      </geometry>
      <origin xyz="0.0 0.0 0.0169" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="index_dp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="index_dp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0338" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="left_hand/middle_ap">
    <inertial>
      <origin xyz="0.012558233920605618 0.0 -0.0006310670311862119" rpy="0.0 0.0 0.0" />
      <mass value="0.0049" />
      <inertia ixx="1.46297972378e-07" ixy="0.0" ixz="1.66272014447e-08" iyy="4.58588908181e-07" iyz="0.0" izz="4.76343743367e-07" />
    </inertial>
    <visual name="middle_ap_visual_0_0">
      <geometry>
        <cylinder radius="0.0062" length="0.017" />
      </geometry>
      <origin xyz="0.0199 0.0 -0.001" rpy="-1.5707963267948966 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <visual name="middle_ap_visual_1_0">
      <geometry>
        <cylinder radius="0.007789999999999999" length="0.019925109786397666" />
      </geometry>
      <origin xyz="0.00995 0.0 -0.0005" rpy="3.141592653589793 1.5205873045117855 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="middle_ap_visual_1_1">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 1.5205873045117855 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="middle_ap_visual_1_2">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="0.0199 0.0 -0.001" rpy="3.141592653589793 1.5205873045117855 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
  </link>
  <link name="left_hand/middle_pp">
    <inertial>
      <origin xyz="-0.001103909834090481 0.0 0.02207819668180962" rpy="0.0 0.0 0.0" />
      <mass value="0.0127" />
      <inertia ixx="3.44370044196e-06" ixy="0.0" ixz="1.45708231173e-07" iyy="3.43250628617e-06" iyz="0.0" izz="5.3682123006e-07" />
    </inertial>
    <visual name="middle_pp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.04004996878900157" />
      </geometry>
      <origin xyz="-0.001 0.0 0.02" rpy="0.0 -0.04995839572194276 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_pp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.04995839572194276 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_pp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="-0.002 0.0 0.04" rpy="0.0 -0.04995839572194276 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_pp_visual_1_0">
      <geometry>
        <cylinder radius="0.0058" length="0.0164" />
      </geometry>
      <origin xyz="-0.002 0.0 0.04" rpy="-1.5707963267948966 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="middle_pp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.04004996878900157" />
      </geometry>
      <origin xyz="-0.001 0.0 0.02" rpy="0.0 -0.04995839572194276 0.0" />
    </collision>
    <collision name="middle_pp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.04995839572194276 0.0" />
    </collision>
    <collision name="middle_pp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="-0.002 0.0 0.04" rpy="0.0 -0.04995839572194276 0.0" />
    </collision>
  </link>
  <link name="left_hand/middle_dp">
    <inertial>
      <origin xyz="0.00041306352210413935 0.0 0.019956466249332748" rpy="0.0 0.0 0.0" />
      <mass value="0.0467" />
      <inertia ixx="1.07496624939e-05" ixy="0.0" ixz="-2.96460037785e-07" iyy="1.08092097038e-05" iyz="0.0" izz="1.94836709512e-06" />
    </inertial>
    <visual name="middle_dp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0358" />
      </geometry>
      <origin xyz="0.0 0.0 0.0179" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_dp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_dp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0358" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_dp_visual_1_0">
      <geometry>
        <sphere radius="0.0076" />
      </geometry>
      <origin xyz="0.0035 0.0 0.035325" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_86_55_52_100" />
    </visual>
    <collision name="middle_dp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0358" />
      </geometry>
      <origin xyz="0.0 0.0 0.0179" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="middle_dp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="middle_dp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0358" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="left_hand/ring_ap">
    <inertial>
      <origin xyz="0.012558233920605618 0.0 -0.0006310670311862119" rpy="0.0 0.0 0.0" />
      <mass value="0.0049" />
      <inertia ixx="1.46297972378e-07" ixy="0.0" ixz="1.66272014447e-08" iyy="4.58588908181e-07" iyz="0.0" izz="4.76343743367e-07" />
    </inertial>
    <visual name="ring_ap_visual_0_0">
      <geometry>
        <cylinder radius="0.0062" length="0.017" />
      </geometry>
      <origin xyz="0.0199 0.0 -0.001" rpy="-1.5707963267948966 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <visual name="ring_ap_visual_1_0">
      <geometry>
        <cylinder radius="0.007789999999999999" length="0.019925109786397666" />
      </geometry>
      <origin xyz="0.00995 0.0 -0.0005" rpy="3.141592653589793 1.5205873045117855 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="ring_ap_visual_1_1">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 1.5205873045117855 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="ring_ap_visual_1_2">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="0.0199 0.0 -0.001" rpy="3.141592653589793 1.5205873045117855 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
  </link>
  <link name="left_hand/ring_pp">
    <inertial>
      <origin xyz="-0.001103909834090481 0.0 0.02207819668180962" rpy="0.0 0.0 0.0" />
      <mass value="0.0127" />
      <inertia ixx="3.44370044196e-06" ixy="0.0" ixz="1.45708231173e-07" iyy="3.43250628617e-06" iyz="0.0" izz="5.3682123006e-07" />
    </inertial>
    <visual name="ring_pp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.04004996878900157" />
      </geometry>
      <origin xyz="-0.001 0.0 0.02" rpy="0.0 -0.04995839572194276 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_pp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.04995839572194276 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_pp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="-0.002 0.0 0.04" rpy="0.0 -0.04995839572194276 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_pp_visual_1_0">
      <geometry>
        <cylinder radius="0.0058" length="0.0164" />
      </geometry>
      <origin xyz="-0.002 0.0 0.04" rpy="-1.5707963267948966 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="ring_pp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.04004996878900157" />
      </geometry>
      <origin xyz="-0.001 0.0 0.02" rpy="0.0 -0.04995839572194276 0.0" />
    </collision>
    <collision name="ring_pp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.04995839572194276 0.0" />
    </collision>
    <collision name="ring_pp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="-0.002 0.0 0.04" rpy="0.0 -0.04995839572194276 0.0" />
    </collision>
  </link>
  <link name="left_hand/ring_dp">
    <inertial>
      <origin xyz="0.00041306352210413935 0.0 0.019956466249332748" rpy="0.0 0.0 0.0" />
      <mass value="0.0467" />
      <inertia ixx="1.07496624939e-05" ixy="0.0" ixz="-2.96460037785e-07" iyy="1.08092097038e-05" iyz="0.0" izz="1.94836709512e-06" />
    </inertial>
    <visual name="ring_dp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0358" />
      </geometry>
      <origin xyz="0.0 0.0 0.0179" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_dp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_dp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0358" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_dp_visual_1_0">
      <geometry>
        <sphere radius="0.0076" />
      </geometry>
      <origin xyz="0.0035 0.0 0.035325" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_86_55_52_100" />
    </visual>
    <collision name="ring_dp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0358" />
      </geometry>
      <origin xyz="0.0 0.0 0.0179" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="ring_dp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="ring_dp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0358" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="left_hand/pinky_ap">
    <inertial>
      <origin xyz="0.011850679268721433 0.0 -0.0006657684982427772" rpy="0.0 0.0 0.0" />
      <mass value="0.0041" />
      <inertia ixx="1.08490789147e-07" ixy="0.0" ixz="1.21202619539e-08" iyy="3.04557825531e-07" iyz="0.0" izz="3.23550538334e-07" />
    </inertial>
    <visual name="pinky_ap_visual_0_0">
      <geometry>
        <cylinder radius="0.0062" length="0.017" />
      </geometry>
      <origin xyz="0.0178 0.0 -0.001" rpy="-1.5707963267948966 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <visual name="pinky_ap_visual_1_0">
      <geometry>
        <cylinder radius="0.0069700000000000005" length="0.01782806775845324" />
      </geometry>
      <origin xyz="0.0089 0.0 -0.0005" rpy="3.141592653589793 1.51467554409372 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="pinky_ap_visual_1_1">
      <geometry>
        <sphere radius="0.0069700000000000005" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 1.51467554409372 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="pinky_ap_visual_1_2">
      <geometry>
        <sphere radius="0.0069700000000000005" />
      </geometry>
      <origin xyz="0.0178 0.0 -0.001" rpy="3.141592653589793 1.51467554409372 3.141592653589793" />
      <material name="left_hand/rgba_80_77_72_100" />
    </visual>
  </link>
  <link name="left_hand/pinky_pp">
    <inertial>
      <origin xyz="-0.0005763816282471916 0.0 0.01786783047566294" rpy="0.0 0.0 0.0" />
      <mass value="0.0081" />
      <inertia ixx="1.4590732878e-06" ixy="0.0" ixz="3.82674178767e-08" iyy="1.44298024274e-06" iyz="0.0" izz="2.7401776646e-07" />
    </inertial>
    <visual name="pinky_pp_visual_0_0">
      <geometry>
        <cylinder radius="0.0085" length="0.031016124838541645" />
      </geometry>
      <origin xyz="-0.0005 0.0 0.0155" rpy="0.0 -0.03224688243525392 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_pp_visual_0_1">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.03224688243525392 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_pp_visual_0_2">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="-0.001 0.0 0.031" rpy="0.0 -0.03224688243525392 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_pp_visual_1_0">
      <geometry>
        <cylinder radius="0.0058" length="0.0164" />
      </geometry>
      <origin xyz="-0.001 0.0 0.031" rpy="-1.5707963267948966 1.5707963267948966 0.0" />
      <material name="left_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="pinky_pp_collision_0_0">
      <geometry>
        <cylinder radius="0.0085" length="0.031016124838541645" />
      </geometry>
      <origin xyz="-0.0005 0.0 0.0155" rpy="0.0 -0.03224688243525392 0.0" />
    </collision>
    <collision name="pinky_pp_collision_0_1">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.03224688243525392 0.0" />
    </collision>
    <collision name="pinky_pp_collision_0_2">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="-0.001 0.0 0.031" rpy="0.0 -0.03224688243525392 0.0" />
    </collision>
  </link>
  <link name="left_hand/pinky_dp">
    <inertial>
      <origin xyz="0.00043270268734730985 0.0 0.016689534685529233" rpy="0.0 0.0 0.0" />
      <mass value="0.0332" />
      <inertia ixx="5.54315897677e-06" ixy="0.0" ixz="-1.82235959737e-07" iyy="5.5872229394e-06" iyz="0.0" izz="1.11313597429e-06" />
    </inertial>
    <visual name="pinky_dp_visual_0_0">
      <geometry>
        <cylinder radius="0.0085" length="0.0298" />
      </geometry>
      <origin xyz="0.0 0.0 0.0149" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_dp_visual_0_1">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_dp_visual_0_2">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0298" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_dp_visual_1_0">
      <geometry>
        <sphere radius="0.0068000000000000005" />
      </geometry>
      <origin xyz="0.0035 0.0 0.029375" rpy="0.0 -0.0 0.0" />
      <material name="left_hand/rgba_86_55_52_100" />
    </visual>
    <collision name="pinky_dp_collision_0_0">
      <geometry>
        <cylinder radius="0.0085" length="0.0298" />
      </geometry>
      <origin xyz="0.0 0.0 0.0149" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="pinky_dp_collision_0_1">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="pinky_dp_collision_0_2">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0298" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="left_hand/palm" />
  <link name="left_hand/thumb_tip" />
  <link name="left_hand/index_tip" />
  <link name="left_hand/middle_tip" />
  <link name="left_hand/ring_tip" />
  <link name="left_hand/pinky_tip" />
  <link name="left_hand/wrist_site" />
  <link name="left_hand/thumb_cmc_site" />
  <link name="left_hand/thumb_abd_site" />
  <link name="left_hand/thumb_mcp_site" />
  <link name="left_hand/thumb_dip_site" />
  <link name="left_hand/index_abd_site" />
  <link name="left_hand/index_mcp_site" />
  <link name="left_hand/index_pip_site" />
  <link name="left_hand/middle_abd_site" />
  <link name="left_hand/middle_mcp_site" />
  <link name="left_hand/middle_pip_site" />
  <link name="left_hand/ring_abd_site" />
  <link name="left_hand/ring_mcp_site" />
  <link name="left_hand/ring_pip_site" />
  <link name="left_hand/pinky_abd_site" />
  <link name="left_hand/pinky_mcp_site" />
  <link name="left_hand/pinky_pip_site" />
  <joint name="left_hand/tower_mount" type="fixed">
    <parent link="left_hand/forearm" />
    <child link="left_hand/tower" />
    <origin xyz="0.01 0.0523 0.0" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
  </joint>
  <joint name="left_hand/wrist" type="revolute">
    <parent link="left_hand/tower" />
    <child link="left_hand/carpals" />
    <origin xyz="0.0 0.0 0.04" rpy="-0.6108652381980153 -0.0 1.5707963267948966" />
    <axis xyz="-1.0 -0.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-1.1344640137963142" upper="0.6108652381980153" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/thumb_cmc" type="revolute">
    <parent link="left_hand/carpals" />
    <child link="left_hand/thumb_tp" />
    <origin xyz="0.0284 0.011 0.0306" rpy="0.6615 -0.3861 1.4329" />
    <axis xyz="0.0 -0.0 1.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.7853981633974483" upper="0.5759586531581288" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/thumb_abd" type="revolute">
    <parent link="left_hand/thumb_tp" />
    <child link="left_hand/thumb_ap" />
    <origin xyz="0.008 0.0 -0.0039" rpy="-1.2217304763960306 -0.0 0.0" />
    <axis xyz="0.0 -0.3420201433256687 -0.9396926207859084" />
    <limit effort="1.0" velocity="10.0" lower="-0.3141592653589793" upper="0.9599310885968813" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/thumb_mcp" type="revolute">
    <parent link="left_hand/thumb_ap" />
    <child link="left_hand/thumb_pp" />
    <origin xyz="0.028 0.0 0.0" rpy="-3.141592653589793 -1.5707963267948966 0.0" />
    <axis xyz="0.0 1.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/thumb_dip" type="revolute">
    <parent link="left_hand/thumb_pp" />
    <child link="left_hand/thumb_dp" />
    <origin xyz="-0.001 0.0 0.032" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 1.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/index_abd" type="revolute">
    <parent link="left_hand/carpals" />
    <child link="left_hand/index_ap" />
    <origin xyz="0.0272 -0.0022 0.0694" rpy="1.6539 -1.3873 0.0043" />
    <axis xyz="0.0 -0.0 1.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="0.5235987755982988" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/index_mcp" type="revolute">
    <parent link="left_hand/index_ap" />
    <child link="left_hand/index_pp" />
    <origin xyz="0.0192 0.0 -0.001" rpy="-0.0 1.5707963267948966 0.0" />
    <axis xyz="0.0 1.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/index_pip" type="revolute">
    <parent link="left_hand/index_pp" />
    <child link="left_hand/index_dp" />
    <origin xyz="-0.0015 0.0 0.037" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 1.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/middle_abd" type="revolute">
    <parent link="left_hand/carpals" />
    <child link="left_hand/middle_ap" />
    <origin xyz="0.0057 -0.004 0.0785" rpy="1.5707963267948966 -1.5682 0.0" />
    <axis xyz="0.0 -0.0 1.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.47123889803846897" upper="0.47123889803846897" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/middle_mcp" type="revolute">
    <parent link="left_hand/middle_ap" />
    <child link="left_hand/middle_pp" />
    <origin xyz="0.0199 0.0 -0.001" rpy="-0.0 1.5707963267948966 0.0" />
    <axis xyz="0.0 1.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/middle_pip" type="revolute">
    <parent link="left_hand/middle_pp" />
    <child link="left_hand/middle_dp" />
    <origin xyz="-0.002 0.0 0.04" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 1.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/ring_abd" type="revolute">
    <parent link="left_hand/carpals" />
    <child link="left_hand/ring_ap" />
    <origin xyz="-0.0153 -0.0032 0.0713" rpy="-1.5707963267948966 -1.4251 3.0543" />
    <axis xyz="0.0 -0.0 1.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.47123889803846897" upper="0.47123889803846897" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/ring_mcp" type="revolute">
    <parent link="left_hand/ring_ap" />
    <child link="left_hand/ring_pp" />
    <origin xyz="0.0199 0.0 -0.001" rpy="-0.0 1.5707963267948966 0.0" />
    <axis xyz="0.0 1.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/ring_pip" type="revolute">
    <parent link="left_hand/ring_pp" />
    <child link="left_hand/ring_dp" />
    <origin xyz="-0.002 0.0 0.04" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 1.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/pinky_abd" type="revolute">
    <parent link="left_hand/carpals" />
    <child link="left_hand/pinky_ap" />
    <origin xyz="-0.0356 0.0007 0.0621" rpy="-1.5295 -1.2029 2.912" />
    <axis xyz="0.0 -0.0 1.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.5235987755982988" upper="0.5235987755982988" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/pinky_mcp" type="revolute">
    <parent link="left_hand/pinky_ap" />
    <child link="left_hand/pinky_pp" />
    <origin xyz="0.0178 0.0 -0.001" rpy="-0.0 1.5707963267948966 0.0" />
    <axis xyz="0.0 1.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/pinky_pip" type="revolute">
    <parent link="left_hand/pinky_pp" />
    <child link="left_hand/pinky_dp" />
    <origin xyz="-0.001 0.0 0.031" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 1.0 -0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="left_hand/palm_joint" type="fixed">
    <parent link="left_hand/carpals" />
    <child link="left_hand/palm" />
    <origin xyz="-0.0029207206078735166 -0.00037525582498988073 0.04454699847740542" rpy="1.5403698436459716 -0.05838550527709439 -3.141592653589793" />
  </joint>
  <joint name="left_hand/thumb_tip_joint" type="fixed">
    <parent link="left_hand/thumb_dp" />
    <child link="left_hand/thumb_tip" />
    <origin xyz="0.0 0.0 0.0305" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/index_tip_joint" type="fixed">
    <parent link="left_hand/index_dp" />
    <child link="left_hand/index_tip" />
    <origin xyz="0.0 0.0 0.0433" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/middle_tip_joint" type="fixed">
    <parent link="left_hand/middle_dp" />
    <child link="left_hand/middle_tip" />
    <origin xyz="0.0 0.0 0.0453" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/ring_tip_joint" type="fixed">
    <parent link="left_hand/ring_dp" />
    <child link="left_hand/ring_tip" />
    <origin xyz="0.0 0.0 0.0453" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/pinky_tip_joint" type="fixed">
    <parent link="left_hand/pinky_dp" />
    <child link="left_hand/pinky_tip" />
    <origin xyz="0.0 0.0 0.0383" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/wrist_site_joint" type="fixed">
    <parent link="left_hand/carpals" />
    <child link="left_hand/wrist_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/thumb_cmc_site_joint" type="fixed">
    <parent link="left_hand/thumb_tp" />
    <child link="left_hand/thumb_cmc_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/thumb_abd_site_joint" type="fixed">
    <parent link="left_hand/thumb_ap" />
    <child link="left_hand/thumb_abd_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/thumb_mcp_site_joint" type="fixed">
    <parent link="left_hand/thumb_pp" />
    <child link="left_hand/thumb_mcp_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/thumb_dip_site_joint" type="fixed">
    <parent link="left_hand/thumb_dp" />
    <child link="left_hand/thumb_dip_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/index_abd_site_joint" type="fixed">
    <parent link="left_hand/index_ap" />
    <child link="left_hand/index_abd_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/index_mcp_site_joint" type="fixed">
    <parent link="left_hand/index_pp" />
    <child link="left_hand/index_mcp_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/index_pip_site_joint" type="fixed">
    <parent link="left_hand/index_dp" />
    <child link="left_hand/index_pip_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/middle_abd_site_joint" type="fixed">
    <parent link="left_hand/middle_ap" />
    <child link="left_hand/middle_abd_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/middle_mcp_site_joint" type="fixed">
    <parent link="left_hand/middle_pp" />
    <child link="left_hand/middle_mcp_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/middle_pip_site_joint" type="fixed">
    <parent link="left_hand/middle_dp" />
    <child link="left_hand/middle_pip_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/ring_abd_site_joint" type="fixed">
    <parent link="left_hand/ring_ap" />
    <child link="left_hand/ring_abd_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/ring_mcp_site_joint" type="fixed">
    <parent link="left_hand/ring_pp" />
    <child link="left_hand/ring_mcp_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/ring_pip_site_joint" type="fixed">
    <parent link="left_hand/ring_dp" />
    <child link="left_hand/ring_pip_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/pinky_abd_site_joint" type="fixed">
    <parent link="left_hand/pinky_ap" />
    <child link="left_hand/pinky_abd_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/pinky_mcp_site_joint" type="fixed">
    <parent link="left_hand/pinky_pp" />
    <child link="left_hand/pinky_mcp_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_hand/pinky_pip_site_joint" type="fixed">
    <parent link="left_hand/pinky_dp" />
    <child link="left_hand/pinky_pip_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="left_arm/hand_mount" type="fixed">
    <origin xyz="-0.008227915216 0.01816215602 0.15" rpy="1.570796327 0 -0.1" />
    <parent link="left_arm/flange" />
    <child link="left_hand/forearm" />
  </joint>
  <link name="right_arm/base">
    <inertial>
      <origin xyz="0 0 0.03125" rpy="3.141592654 0 0" />
      <mass value="1.1432285" />
      <inertia ixx="0.002076109275" ixy="0" ixz="0" iyy="0.002076109275" iyz="0" izz="0.001044129254" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.03125" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.045" length="0.0625" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0.03125" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.045" length="0.0625" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0 0 0.0625" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="right_arm/mount" type="fixed">
    <origin xyz="0 -0.031 0.698" rpy="1.570796327 0 0" />
    <parent link="world" />
    <child link="right_arm/base" />
  </joint>
  <link name="right_arm/link1">
    <inertial>
      <origin xyz="-0.008840108368 0 0.01762147847" rpy="0 -0.467180692 0" />
      <mass value="1.1416685" />
      <inertia ixx="0.002116919981" ixy="0" ixz="0" iyy="0.002115836361" iyz="0" izz="0.00113965274" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04725" length="0.081" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04725" length="0.081" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.01505 0 0.03" rpy="0 -0.4649800532 0" />
      <geometry>
        <cylinder radius="0.045" length="0.06712682027" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="-0.01505 0 0.03" rpy="0 -0.4649800532 0" />
      <geometry>
        <cylinder radius="0.045" length="0.06712682027" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="-0.0301 0 0.06" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="right_arm/joint1" type="revolute">
    <origin xyz="0 0 0.0625" rpy="0 0 0" />
    <parent link="right_arm/base" />
    <child link="right_arm/link1" />
    <axis xyz="0 0 1" />
    <limit lower="-1.396263" upper="3.490659" effort="54" velocity="3" />
  </joint>
  <link name="right_arm/link2">
    <inertial>
      <origin xyz="0.009235976178 0 0.02032835288" rpy="0 0.4250895842 0" />
      <mass value="0.2775093" />
      <inertia ixx="0.0004842243333" ixy="0" ixz="0" iyy="0.0004834240754" iyz="0" izz="0.0002184734595" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -1.570796327 0" />
      <geometry>
        <cylinder radius="0.042" length="0.072" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -1.570796327 0" />
      <geometry>
        <cylinder radius="0.042" length="0.072" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.01505 0 0.033125" rpy="0 0.4264568932 0" />
      <geometry>
        <cylinder radius="0.04" length="0.07276724881" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0.01505 0 0.033125" rpy="0 0.4264568932 0" />
      <geometry>
        <cylinder radius="0.04" length="0.07276724881" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0.0301 0 0.06625" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="right_arm/joint2" type="revolute">
    <origin xyz="-0.0301 0 0.06" rpy="1.570796327 0 0" />
    <parent link="right_arm/link1" />
    <child link="right_arm/link2" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.1745327" upper="3.3161253" effort="54" velocity="3" />
  </joint>
  <link name="right_arm/link3">
    <inertial>
      <origin xyz="0 0.01143373964 0.05580753871" rpy="0 0.2022131473 1.570796327" />
      <mass value="1.0738633" />
      <inertia ixx="0.004809212425" ixy="0" ixz="0" iyy="0.00480910566" iyz="0" izz="0.0008514795314" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.042" length="0.072" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.042" length="0.072" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.01575 0.076875" rpy="-0.2020815612 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.1569436603" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0.01575 0.076875" rpy="-0.2020815612 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.1569436603" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0 0.0315 0.15375" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="right_arm/joint3" type="revolute">
    <origin xyz="0.0301 0 0.06625" rpy="0 0 0" />
    <parent link="right_arm/link2" />
    <child link="right_arm/link3" />
    <axis xyz="0 0 1" />
    <limit lower="-1.570796" upper="1.570796" effort="28" velocity="3" />
  </joint>
  <link name="right_arm/link4">
    <inertial>
      <origin xyz="0 -0.01050939542 0.03186181787" rpy="0 -0.318122385 1.570796327" />
      <mass value="1.3699337" />
      <inertia ixx="0.003253116786" ixy="0" ixz="0" iyy="0.003249777085" iyz="0" izz="0.0009752622201" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.570796327 0 0" />
      <geometry>
        <cylinder radius="0.0399" length="0.0684" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.570796327 0 0" />
      <geometry>
        <cylinder radius="0.0399" length="0.0684" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.01575 0.04775" rpy="0.3186059107 0 0" />
      <geometry>
        <cylinder radius="0.038" length="0.1005609268" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 -0.01575 0.04775" rpy="0.3186059107 0 0" />
      <geometry>
        <cylinder radius="0.038" length="0.1005609268" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.038" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0 -0.0315 0.0955" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.038" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="right_arm/joint4" type="revolute">
    <origin xyz="0 0.0315 0.15375" rpy="0 0 0" />
    <parent link="right_arm/link3" />
    <child link="right_arm/link4" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="2.443461" effort="28" velocity="3" />
  </joint>
  <link name="right_arm/link5">
    <inertial>
      <origin xyz="0.01337568317 0 0.04298052859" rpy="0 0.3019337242 0" />
      <mass value="0.5506588" />
      <inertia ixx="0.00167218986" ixy="0" ixz="0" iyy="0.00167209376" iyz="0" izz="0.0003341009488" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.03675" length="0.063" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.03675" length="0.063" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.01875 0 0.06025" rpy="0 0.3017031152 0" />
      <geometry>
        <cylinder radius="0.035" length="0.1262002377" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0.01875 0 0.06025" rpy="0 0.3017031152 0" />
      <geometry>
        <cylinder radius="0.035" length="0.1262002377" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.035" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0.0375 0 0.1205" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.035" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="right_arm/joint5" type="revolute">
    <origin xyz="0 -0.0315 0.0955" rpy="0 0 0" />
    <parent link="right_arm/link4" />
    <child link="right_arm/link5" />
    <axis xyz="0 0 1" />
    <limit lower="-1.570796" upper="1.570796" effort="10" velocity="4" />
  </joint>
  <link name="right_arm/link6">
    <inertial>
      <origin xyz="-0.01046229571 0 0" rpy="1.570796327 0 1.570796327" />
      <mass value="0.3540203" />
      <inertia ixx="0.0002799455654" ixy="0" ixz="0" iyy="0.0002799455654" iyz="0" izz="0.0001787046475" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.570796327 0" />
      <geometry>
        <cylinder radius="0.0336" length="0.0576" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.570796327 0" />
      <geometry>
        <cylinder radius="0.0336" length="0.0576" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.01875 0 0" rpy="0 -1.570796327 0" />
      <geometry>
        <cylinder radius="0.032" length="0.0375" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="-0.01875 0 0" rpy="0 -1.570796327 0" />
      <geometry>
        <cylinder radius="0.032" length="0.0375" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="-0.0375 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="right_arm/joint6" type="revolute">
    <origin xyz="0.0375 0 0.1205" rpy="0 0 0" />
    <parent link="right_arm/link5" />
    <child link="right_arm/link6" />
    <axis xyz="1 0 0" />
    <limit lower="-0.785398" upper="0.785398" effort="10" velocity="4" />
  </joint>
  <link name="right_arm/link7">
    <inertial>
      <origin xyz="0 -0.001557637843 0.03464878846" rpy="0 -0.04487465791 1.570796327" />
      <mass value="0.5499771" />
      <inertia ixx="0.001150097946" ixy="0" ixz="0" iyy="0.001149125105" iyz="0" izz="0.0002778535081" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.570796327 0 0" />
      <geometry>
        <cylinder radius="0.0336" length="0.0576" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.570796327 0 0" />
      <geometry>
        <cylinder radius="0.0336" length="0.0576" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.00225 0.05005" rpy="0.04492479757 0 0" />
      <geometry>
        <cylinder radius="0.032" length="0.1002010978" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <collision>
      <origin xyz="0 -0.00225 0.05005" rpy="0.04492479757 0 0" />
      <geometry>
        <cylinder radius="0.032" length="0.1002010978" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="arm_white" />
    </visual>
    <visual>
      <origin xyz="0 -0.0045 0.1001" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="arm_white" />
    </visual>
  </link>
  <joint name="right_arm/joint7" type="revolute">
    <origin xyz="-0.0375 0 0" rpy="0 0 0" />
    <parent link="right_arm/link6" />
    <child link="right_arm/link7" />
    <axis xyz="0 1 0" />
    <limit lower="-1.570796" upper="1.570796" effort="10" velocity="4" />
  </joint>
  <link name="right_arm/flange" />
  <joint name="right_arm/flange_fixed" type="fixed">
    <origin xyz="0 -0.0045 0.1001" rpy="0 0 0" />
    <parent link="right_arm/link7" />
    <child link="right_arm/flange" />
  </joint>
  <material name="right_hand/rgba_16_17_19_100">
    <color rgba="0.16 0.17 0.19 1.0" />
  </material>
  <material name="right_hand/rgba_80_77_72_100">
    <color rgba="0.8 0.77 0.72 1.0" />
  </material>
  <material name="right_hand/rgba_22_23_25_100">
    <color rgba="0.22 0.23 0.25 1.0" />
  </material>
  <material name="right_hand/rgba_92_89_84_100">
    <color rgba="0.92 0.89 0.84 1.0" />
  </material>
  <material name="right_hand/rgba_86_55_52_100">
    <color rgba="0.86 0.55 0.52 1.0" />
  </material>
  <link name="right_hand/forearm">
    <inertial>
      <origin xyz="-0.01 -0.05500000000000001 0.0021036585365853656" rpy="0.0 0.0 0.0" />
      <mass value="0.65" />
      <inertia ixx="0.00220913956041" ixy="0.0" ixz="0.0" iyy="0.000643915779918" iyz="0.0" izz="0.00232116849593" />
    </inertial>
    <visual name="forearm_visual_0_0">
      <geometry>
        <box size="0.084 0.19 0.066" />
      </geometry>
      <origin xyz="-0.01 -0.055 0.0" rpy="0.0 0.0 0.0" />
      <material name="right_hand/rgba_16_17_19_100" />
    </visual>
    <visual name="forearm_visual_1_0">
      <geometry>
        <box size="0.076 0.18 0.005" />
      </geometry>
      <origin xyz="-0.01 -0.055 0.0345" rpy="0.0 0.0 0.0" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <collision name="forearm_collision_0_0">
      <geometry>
        <box size="0.084 0.19 0.066" />
      </geometry>
      <origin xyz="-0.01 -0.055 0.0" rpy="0.0 0.0 0.0" />
    </collision>
  </link>
  <link name="right_hand/tower">
    <inertial>
      <origin xyz="0.0 9.185571054235708e-19 0.019353167544935945" rpy="0.0 0.0 0.0" />
      <mass value="0.1857" />
      <inertia ixx="0.000108428569757" ixy="2.16960741739e-21" ixz="-7.05296610493e-38" iyy="6.18499512406e-05" iyz="5.0223980935e-22" izz="9.2709992042e-05" />
    </inertial>
    <visual name="tower_visual_0_0">
      <geometry>
        <box size="0.06 0.032 0.044" />
      </geometry>
      <origin xyz="0.0 0.0 0.011700000000000002" rpy="1.5707963267948966 -6.123233995736766e-17 -1.5707963267948966" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="tower_visual_1_0">
      <geometry>
        <box size="0.008 0.036 0.03" />
      </geometry>
      <origin xyz="-1.7145055188062944e-18 0.028000000000000004 0.027700000000000002" rpy="1.5707963267948966 -6.123233995736766e-17 -1.5707963267948966" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="tower_visual_2_0">
      <geometry>
        <box size="0.008 0.036 0.03" />
      </geometry>
      <origin xyz="1.7145055188062944e-18 -0.027999999999999997 0.027700000000000002" rpy="1.5707963267948966 -6.123233995736766e-17 -1.5707963267948966" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="tower_visual_3_0">
      <geometry>
        <cylinder radius="0.011" length="0.064" />
      </geometry>
      <origin xyz="0.0 1.734723475976807e-18 0.039999999999999994" rpy="1.5707963267948966 -0.0 0.0" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="tower_collision_0_0">
      <geometry>
        <box size="0.06 0.032 0.044" />
      </geometry>
      <origin xyz="0.0 0.0 0.011700000000000002" rpy="1.5707963267948966 -6.123233995736766e-17 -1.5707963267948966" />
    </collision>
  </link>
  <link name="right_hand/carpals">
    <inertial>
      <origin xyz="0.003698482674834975 -0.002326934293434795 0.03954470605147617" rpy="0.0 0.0 0.0" />
      <mass value="0.1354" />
      <inertia ixx="6.04627168848e-05" ixy="-2.65745989476e-07" ixz="-3.68896113105e-07" iyy="0.000130216334133" iyz="-1.56559677014e-08" izz="8.29278540822e-05" />
    </inertial>
    <visual name="carpals_visual_0_0">
      <geometry>
        <box size="0.086 0.023 0.058" />
      </geometry>
      <origin xyz="0.004 -0.001 0.038" rpy="0.0 0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="carpals_visual_1_0">
      <geometry>
        <box size="0.08 0.004 0.052" />
      </geometry>
      <origin xyz="0.004 -0.013 0.036" rpy="0.0 0.0 0.0" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="carpals_visual_2_0">
      <geometry>
        <cylinder radius="0.01" length="0.0682934843158555" />
      </geometry>
      <origin xyz="0.004 -0.002 0.065" rpy="3.112303095324182 1.4827889532671559 3.141592653589793" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="carpals_visual_2_1">
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <origin xyz="-0.030000000000000002 -0.003 0.068" rpy="3.112303095324182 1.4827889532671559 3.141592653589793" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="carpals_visual_2_2">
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <origin xyz="0.038000000000000006 -0.001 0.062" rpy="3.112303095324182 1.4827889532671559 3.141592653589793" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="carpals_visual_3_0">
      <geometry>
        <box size="0.04 0.02 0.016" />
      </geometry>
      <origin xyz="0.0 -0.001 0.007" rpy="0.0 0.0 0.0" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <collision name="carpals_collision_0_0">
      <geometry>
        <box size="0.086 0.023 0.058" />
      </geometry>
      <origin xyz="0.004 -0.001 0.038" rpy="0.0 0.0 0.0" />
    </collision>
  </link>
  <link name="right_hand/thumb_tp">
    <inertial>
      <origin xyz="-0.00221155988283345 0.0 -0.0015252454721729441" rpy="0.0 0.0 0.0" />
      <mass value="0.008" />
      <inertia ixx="2.09896161722e-07" ixy="0.0" ixz="-4.12059900438e-08" iyy="3.10647905057e-07" iyz="0.0" izz="3.27238789005e-07" />
    </inertial>
    <visual name="thumb_tp_visual_0_0">
      <geometry>
        <cylinder radius="0.0085" length="0.01" />
      </geometry>
      <origin xyz="0.0 0.0 -0.001" rpy="3.141592653589793 -0.0 3.141592653589793" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <visual name="thumb_tp_visual_1_0">
      <geometry>
        <cylinder radius="0.007" length="0.0089" />
      </geometry>
      <origin xyz="-0.004 0.0 -0.00195" rpy="3.141592653589793 -1.1171986306871249 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="thumb_tp_visual_1_1">
      <geometry>
        <sphere radius="0.007" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 -1.1171986306871249 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="thumb_tp_visual_1_2">
      <geometry>
        <sphere radius="0.007" />
      </geometry>
      <origin xyz="-0.008 0.0 -0.0039" rpy="3.141592653589793 -1.1171986306871249 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
  </link>
  <link name="right_hand/thumb_ap">
    <inertial>
      <origin xyz="-0.014000000000000002 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.007" />
      <inertia ixx="2.16851195876e-07" ixy="0.0" ixz="0.0" iyy="1.01164045704e-06" iyz="0.0" izz="1.01164045704e-06" />
    </inertial>
    <visual name="thumb_ap_visual_0_0">
      <geometry>
        <cylinder radius="0.0081" length="0.028" />
      </geometry>
      <origin xyz="-0.014 0.0 0.0" rpy="-0.0 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="thumb_ap_visual_0_1">
      <geometry>
        <sphere radius="0.0081" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="thumb_ap_visual_0_2">
      <geometry>
        <sphere radius="0.0081" />
      </geometry>
      <origin xyz="-0.028 0.0 0.0" rpy="-0.0 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <collision name="thumb_ap_collision_0_0">
      <geometry>
        <cylinder radius="0.0081" length="0.028" />
      </geometry>
      <origin xyz="-0.014 0.0 0.0" rpy="-0.0 -1.5707963267948966 0.0" />
    </collision>
    <collision name="thumb_ap_collision_0_1">
      <geometry>
        <sphere radius="0.0081" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 -1.5707963267948966 0.0" />
    </collision>
    <collision name="thumb_ap_collision_0_2">
      <geometry>
        <sphere radius="0.0081" />
      </geometry>
      <origin xyz="-0.028 0.0 0.0" rpy="-0.0 -1.5707963267948966 0.0" />
    </collision>
  </link>
  <link name="right_hand/thumb_pp">
    <inertial>
      <origin xyz="0.00043966971828799794 0.0 0.017930569014784067" rpy="0.0 0.0 0.0" />
      <mass value="0.0105" />
      <inertia ixx="2.02773302262e-06" ixy="0.0" ixz="-3.33798428299e-08" iyy="2.01357249327e-06" iyz="0.0" izz="3.90776047676e-07" />
    </inertial>
    <visual name="thumb_pp_visual_0_0">
      <geometry>
        <cylinder radius="0.009" length="0.032015621187164243" />
      </geometry>
      <origin xyz="0.0005 0.0 0.016" rpy="0.0 0.031239833430268277 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_pp_visual_0_1">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.031239833430268277 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_pp_visual_0_2">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.001 0.0 0.032" rpy="0.0 0.031239833430268277 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_pp_visual_1_0">
      <geometry>
        <cylinder radius="0.0056" length="0.0156" />
      </geometry>
      <origin xyz="0.0 0.0 0.032" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="thumb_pp_collision_0_0">
      <geometry>
        <cylinder radius="0.009" length="0.032015621187164243" />
      </geometry>
      <origin xyz="0.0005 0.0 0.016" rpy="0.0 0.031239833430268277 0.0" />
    </collision>
    <collision name="thumb_pp_collision_0_1">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.031239833430268277 0.0" />
    </collision>
    <collision name="thumb_pp_collision_0_2">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.001 0.0 0.032" rpy="0.0 0.031239833430268277 0.0" />
    </collision>
  </link>
  <link name="right_hand/thumb_dp">
    <inertial>
      <origin xyz="-0.000542427605690647 0.0 0.012346286953889616" rpy="0.0 0.0 0.0" />
      <mass value="0.0082" />
      <inertia ixx="9.4900122227e-07" ixy="0.0" ixz="3.87133006714e-08" iyy="9.62156227353e-07" iyz="0.0" izz="3.00033379333e-07" />
    </inertial>
    <visual name="thumb_dp_visual_0_0">
      <geometry>
        <cylinder radius="0.009" length="0.0215" />
      </geometry>
      <origin xyz="0.0 0.0 0.01075" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_dp_visual_0_1">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_dp_visual_0_2">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0215" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="thumb_dp_visual_1_0">
      <geometry>
        <sphere radius="0.0072" />
      </geometry>
      <origin xyz="-0.0035 0.0 0.02105" rpy="0.0 0.0 0.0" />
      <material name="right_hand/rgba_86_55_52_100" />
    </visual>
    <collision name="thumb_dp_collision_0_0">
      <geometry>
        <cylinder radius="0.009" length="0.0215" />
      </geometry>
      <origin xyz="0.0 0.0 0.01075" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="thumb_dp_collision_0_1">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="thumb_dp_collision_0_2">
      <geometry>
        <sphere radius="0.009" />
      </geometry>
      <origin xyz="0.0 0.0 0.0215" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="right_hand/index_ap">
    <inertial>
      <origin xyz="-0.012160052773826395 0.0 -0.0006333360819701248" rpy="0.0 0.0 0.0" />
      <mass value="0.0046" />
      <inertia ixx="1.37297430478e-07" ixy="0.0" ixz="-1.52272797307e-08" iyy="4.11906879759e-07" iyz="0.0" izz="4.28868113822e-07" />
    </inertial>
    <visual name="index_ap_visual_0_0">
      <geometry>
        <cylinder radius="0.0062" length="0.017" />
      </geometry>
      <origin xyz="-0.0192 0.0 -0.001" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <visual name="index_ap_visual_1_0">
      <geometry>
        <cylinder radius="0.007789999999999999" length="0.019226024029944413" />
      </geometry>
      <origin xyz="-0.0096 0.0 -0.0005" rpy="3.141592653589793 -1.5187600119856803 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="index_ap_visual_1_1">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 -1.5187600119856803 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="index_ap_visual_1_2">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="-0.0192 0.0 -0.001" rpy="3.141592653589793 -1.5187600119856803 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
  </link>
  <link name="right_hand/index_pp">
    <inertial>
      <origin xyz="0.0008321488703598508 0.0 0.02052633880220965" rpy="0.0 0.0 0.0" />
      <mass value="0.0114" />
      <inertia ixx="2.77258961207e-06" ixy="0.0" ixz="-9.32178401481e-08" iyy="2.75888327188e-06" iyz="0.0" izz="4.76995323379e-07" />
    </inertial>
    <visual name="index_pp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.03703039292257105" />
      </geometry>
      <origin xyz="0.00075 0.0 0.0185" rpy="0.0 0.04051835247834694 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_pp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.04051835247834694 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_pp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0015 0.0 0.037" rpy="0.0 0.04051835247834694 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_pp_visual_1_0">
      <geometry>
        <cylinder radius="0.0058" length="0.0164" />
      </geometry>
      <origin xyz="0.0015 0.0 0.037" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="index_pp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.03703039292257105" />
      </geometry>
      <origin xyz="0.00075 0.0 0.0185" rpy="0.0 0.04051835247834694 0.0" />
    </collision>
    <collision name="index_pp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.04051835247834694 0.0" />
    </collision>
    <collision name="index_pp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0015 0.0 0.037" rpy="0.0 0.04051835247834694 0.0" />
    </collision>
  </link>
  <link name="right_hand/index_dp">
    <inertial>
      <origin xyz="-0.0004286649544241326 0.0 0.01891166339326182" rpy="0.0 0.0 0.0" />
      <mass value="0.0468" />
      <inertia ixx="9.95699547672e-06" ixy="0.0" ixz="2.89153438687e-07" iyy="1.00186111258e-05" iyz="0.0" izz="1.94620902066e-06" />
    </inertial>
    <visual name="index_dp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0338" />
      </geometry>
      <origin xyz="0.0 0.0 0.0169" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_dp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_dp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0338" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="index_dp_visual_1_0">
      <geometry>
        <sphere radius="0.0076" />
      </geometry>
      <origin xyz="-0.0035 0.0 0.033325" rpy="0.0 0.0 0.0" />
      <material name="right_hand/rgba_86_55_52_100" />
    </visual>
    <collision name="index_dp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0338" />
      </geometry>
      <origin xyz="0.0 0.0 0.0169" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="index_dp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="index_dp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0338" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="right_hand/middle_ap">
    <inertial>
      <origin xyz="-0.012558233920605618 0.0 -0.0006310670311862119" rpy="0.0 0.0 0.0" />
      <mass value="0.0049" />
      <inertia ixx="1.46297972378e-07" ixy="0.0" ixz="-1.66272014447e-08" iyy="4.58588908181e-07" iyz="0.0" izz="4.76343743367e-07" />
    </inertial>
    <visual name="middle_ap_visual_0_0">
      <geometry>
        <cylinder radius="0.0062" length="0.017" />
      </geometry>
      <origin xyz="-0.0199 0.0 -0.001" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <visual name="middle_ap_visual_1_0">
      <geometry>
        <cylinder radius="0.007789999999999999" length="0.019925109786397666" />
      </geometry>
      <origin xyz="-0.00995 0.0 -0.0005" rpy="3.141592653589793 -1.5205873045117855 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="middle_ap_visual_1_1">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 -1.5205873045117855 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="middle_ap_visual_1_2">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="-0.0199 0.0 -0.001" rpy="3.141592653589793 -1.5205873045117855 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
  </link>
  <link name="right_hand/middle_pp">
    <inertial>
      <origin xyz="0.001103909834090481 0.0 0.02207819668180962" rpy="0.0 0.0 0.0" />
      <mass value="0.0127" />
      <inertia ixx="3.44370044196e-06" ixy="0.0" ixz="-1.45708231173e-07" iyy="3.43250628617e-06" iyz="0.0" izz="5.3682123006e-07" />
    </inertial>
    <visual name="middle_pp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.04004996878900157" />
      </geometry>
      <origin xyz="0.001 0.0 0.02" rpy="0.0 0.04995839572194276 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_pp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.04995839572194276 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_pp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.002 0.0 0.04" rpy="0.0 0.04995839572194276 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_pp_visual_1_0">
      <geometry>
        <cylinder radius="0.0058" length="0.0164" />
      </geometry>
      <origin xyz="0.002 0.0 0.04" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="middle_pp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.04004996878900157" />
      </geometry>
      <origin xyz="0.001 0.0 0.02" rpy="0.0 0.04995839572194276 0.0" />
    </collision>
    <collision name="middle_pp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.04995839572194276 0.0" />
    </collision>
    <collision name="middle_pp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.002 0.0 0.04" rpy="0.0 0.04995839572194276 0.0" />
    </collision>
  </link>
  <link name="right_hand/middle_dp">
    <inertial>
      <origin xyz="-0.00041306352210413935 0.0 0.019956466249332748" rpy="0.0 0.0 0.0" />
      <mass value="0.0467" />
      <inertia ixx="1.07496624939e-05" ixy="0.0" ixz="2.96460037785e-07" iyy="1.08092097038e-05" iyz="0.0" izz="1.94836709512e-06" />
    </inertial>
    <visual name="middle_dp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0358" />
      </geometry>
      <origin xyz="0.0 0.0 0.0179" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_dp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_dp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0358" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="middle_dp_visual_1_0">
      <geometry>
        <sphere radius="0.0076" />
      </geometry>
      <origin xyz="-0.0035 0.0 0.035325" rpy="0.0 0.0 0.0" />
      <material name="right_hand/rgba_86_55_52_100" />
    </visual>
    <collision name="middle_dp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0358" />
      </geometry>
      <origin xyz="0.0 0.0 0.0179" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="middle_dp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="middle_dp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0358" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="right_hand/ring_ap">
    <inertial>
      <origin xyz="-0.012558233920605618 0.0 -0.0006310670311862119" rpy="0.0 0.0 0.0" />
      <mass value="0.0049" />
      <inertia ixx="1.46297972378e-07" ixy="0.0" ixz="-1.66272014447e-08" iyy="4.58588908181e-07" iyz="0.0" izz="4.76343743367e-07" />
    </inertial>
    <visual name="ring_ap_visual_0_0">
      <geometry>
        <cylinder radius="0.0062" length="0.017" />
      </geometry>
      <origin xyz="-0.0199 0.0 -0.001" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <visual name="ring_ap_visual_1_0">
      <geometry>
        <cylinder radius="0.007789999999999999" length="0.019925109786397666" />
      </geometry>
      <origin xyz="-0.00995 0.0 -0.0005" rpy="3.141592653589793 -1.5205873045117855 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="ring_ap_visual_1_1">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 -1.5205873045117855 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="ring_ap_visual_1_2">
      <geometry>
        <sphere radius="0.007789999999999999" />
      </geometry>
      <origin xyz="-0.0199 0.0 -0.001" rpy="3.141592653589793 -1.5205873045117855 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
  </link>
  <link name="right_hand/ring_pp">
    <inertial>
      <origin xyz="0.001103909834090481 0.0 0.02207819668180962" rpy="0.0 0.0 0.0" />
      <mass value="0.0127" />
      <inertia ixx="3.44370044196e-06" ixy="0.0" ixz="-1.45708231173e-07" iyy="3.43250628617e-06" iyz="0.0" izz="5.3682123006e-07" />
    </inertial>
    <visual name="ring_pp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.04004996878900157" />
      </geometry>
      <origin xyz="0.001 0.0 0.02" rpy="0.0 0.04995839572194276 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_pp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.04995839572194276 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_pp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.002 0.0 0.04" rpy="0.0 0.04995839572194276 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_pp_visual_1_0">
      <geometry>
        <cylinder radius="0.0058" length="0.0164" />
      </geometry>
      <origin xyz="0.002 0.0 0.04" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="ring_pp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.04004996878900157" />
      </geometry>
      <origin xyz="0.001 0.0 0.02" rpy="0.0 0.04995839572194276 0.0" />
    </collision>
    <collision name="ring_pp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.04995839572194276 0.0" />
    </collision>
    <collision name="ring_pp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.002 0.0 0.04" rpy="0.0 0.04995839572194276 0.0" />
    </collision>
  </link>
  <link name="right_hand/ring_dp">
    <inertial>
      <origin xyz="-0.00041306352210413935 0.0 0.019956466249332748" rpy="0.0 0.0 0.0" />
      <mass value="0.0467" />
      <inertia ixx="1.07496624939e-05" ixy="0.0" ixz="2.96460037785e-07" iyy="1.08092097038e-05" iyz="0.0" izz="1.94836709512e-06" />
    </inertial>
    <visual name="ring_dp_visual_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0358" />
      </geometry>
      <origin xyz="0.0 0.0 0.0179" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_dp_visual_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_dp_visual_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0358" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="ring_dp_visual_1_0">
      <geometry>
        <sphere radius="0.0076" />
      </geometry>
      <origin xyz="-0.0035 0.0 0.035325" rpy="0.0 0.0 0.0" />
      <material name="right_hand/rgba_86_55_52_100" />
    </visual>
    <collision name="ring_dp_collision_0_0">
      <geometry>
        <cylinder radius="0.0095" length="0.0358" />
      </geometry>
      <origin xyz="0.0 0.0 0.0179" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="ring_dp_collision_0_1">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="ring_dp_collision_0_2">
      <geometry>
        <sphere radius="0.0095" />
      </geometry>
      <origin xyz="0.0 0.0 0.0358" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="right_hand/pinky_ap">
    <inertial>
      <origin xyz="-0.011850679268721433 0.0 -0.0006657684982427772" rpy="0.0 0.0 0.0" />
      <mass value="0.0041" />
      <inertia ixx="1.08490789147e-07" ixy="0.0" ixz="-1.21202619539e-08" iyy="3.04557825531e-07" iyz="0.0" izz="3.23550538334e-07" />
    </inertial>
    <visual name="pinky_ap_visual_0_0">
      <geometry>
        <cylinder radius="0.0062" length="0.017" />
      </geometry>
      <origin xyz="-0.0178 0.0 -0.001" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <visual name="pinky_ap_visual_1_0">
      <geometry>
        <cylinder radius="0.0069700000000000005" length="0.01782806775845324" />
      </geometry>
      <origin xyz="-0.0089 0.0 -0.0005" rpy="3.141592653589793 -1.51467554409372 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="pinky_ap_visual_1_1">
      <geometry>
        <sphere radius="0.0069700000000000005" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 -1.51467554409372 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
    <visual name="pinky_ap_visual_1_2">
      <geometry>
        <sphere radius="0.0069700000000000005" />
      </geometry>
      <origin xyz="-0.0178 0.0 -0.001" rpy="3.141592653589793 -1.51467554409372 3.141592653589793" />
      <material name="right_hand/rgba_80_77_72_100" />
    </visual>
  </link>
  <link name="right_hand/pinky_pp">
    <inertial>
      <origin xyz="0.0005763816282471916 0.0 0.01786783047566294" rpy="0.0 0.0 0.0" />
      <mass value="0.0081" />
      <inertia ixx="1.4590732878e-06" ixy="0.0" ixz="-3.82674178767e-08" iyy="1.44298024274e-06" iyz="0.0" izz="2.7401776646e-07" />
    </inertial>
    <visual name="pinky_pp_visual_0_0">
      <geometry>
        <cylinder radius="0.0085" length="0.031016124838541645" />
      </geometry>
      <origin xyz="0.0005 0.0 0.0155" rpy="0.0 0.03224688243525392 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_pp_visual_0_1">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.03224688243525392 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_pp_visual_0_2">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.001 0.0 0.031" rpy="0.0 0.03224688243525392 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_pp_visual_1_0">
      <geometry>
        <cylinder radius="0.0058" length="0.0164" />
      </geometry>
      <origin xyz="0.001 0.0 0.031" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
      <material name="right_hand/rgba_22_23_25_100" />
    </visual>
    <collision name="pinky_pp_collision_0_0">
      <geometry>
        <cylinder radius="0.0085" length="0.031016124838541645" />
      </geometry>
      <origin xyz="0.0005 0.0 0.0155" rpy="0.0 0.03224688243525392 0.0" />
    </collision>
    <collision name="pinky_pp_collision_0_1">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.03224688243525392 0.0" />
    </collision>
    <collision name="pinky_pp_collision_0_2">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.001 0.0 0.031" rpy="0.0 0.03224688243525392 0.0" />
    </collision>
  </link>
  <link name="right_hand/pinky_dp">
    <inertial>
      <origin xyz="-0.00043270268734730985 0.0 0.016689534685529233" rpy="0.0 0.0 0.0" />
      <mass value="0.0332" />
      <inertia ixx="5.54315897677e-06" ixy="0.0" ixz="1.82235959737e-07" iyy="5.5872229394e-06" iyz="0.0" izz="1.11313597429e-06" />
    </inertial>
    <visual name="pinky_dp_visual_0_0">
      <geometry>
        <cylinder radius="0.0085" length="0.0298" />
      </geometry>
      <origin xyz="0.0 0.0 0.0149" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_dp_visual_0_1">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_dp_visual_0_2">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0298" rpy="0.0 -0.0 0.0" />
      <material name="right_hand/rgba_92_89_84_100" />
    </visual>
    <visual name="pinky_dp_visual_1_0">
      <geometry>
        <sphere radius="0.0068000000000000005" />
      </geometry>
      <origin xyz="-0.0035 0.0 0.029375" rpy="0.0 0.0 0.0" />
      <material name="right_hand/rgba_86_55_52_100" />
    </visual>
    <collision name="pinky_dp_collision_0_0">
      <geometry>
        <cylinder radius="0.0085" length="0.0298" />
      </geometry>
      <origin xyz="0.0 0.0 0.0149" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="pinky_dp_collision_0_1">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
    </collision>
    <collision name="pinky_dp_collision_0_2">
      <geometry>
        <sphere radius="0.0085" />
      </geometry>
      <origin xyz="0.0 0.0 0.0298" rpy="0.0 -0.0 0.0" />
    </collision>
  </link>
  <link name="right_hand/palm" />
  <link name="right_hand/thumb_tip" />
  <link name="right_hand/index_tip" />
  <link name="right_hand/middle_tip" />
  <link name="right_hand/ring_tip" />
  <link name="right_hand/pinky_tip" />
  <link name="right_hand/wrist_site" />
  <link name="right_hand/thumb_cmc_site" />
  <link name="right_hand/thumb_abd_site" />
  <link name="right_hand/thumb_mcp_site" />
  <link name="right_hand/thumb_dip_site" />
  <link name="right_hand/index_abd_site" />
  <link name="right_hand/index_mcp_site" />
  <link name="right_hand/index_pip_site" />
  <link name="right_hand/middle_abd_site" />
  <link name="right_hand/middle_mcp_site" />
  <link name="right_hand/middle_pip_site" />
  <link name="right_hand/ring_abd_site" />
  <link name="right_hand/ring_mcp_site" />
  <link name="right_hand/ring_pip_site" />
  <link name="right_hand/pinky_abd_site" />
  <link name="right_hand/pinky_mcp_site" />
  <link name="right_hand/pinky_pip_site" />
  <joint name="right_hand/tower_mount" type="fixed">
    <parent link="right_hand/forearm" />
    <child link="right_hand/tower" />
    <origin xyz="-0.01 0.0523 0.0" rpy="-1.5707963267948966 1.5707963267948966 0.0" />
  </joint>
  <joint name="right_hand/wrist" type="revolute">
    <parent link="right_hand/tower" />
    <child link="right_hand/carpals" />
    <origin xyz="0.0 0.0 0.04" rpy="-0.6108652381980153 0.0 -1.5707963267948966" />
    <axis xyz="-1.0 0.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-1.1344640137963142" upper="0.6108652381980153" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/thumb_cmc" type="revolute">
    <parent link="right_hand/carpals" />
    <child link="right_hand/thumb_tp" />
    <origin xyz="-0.0284 0.011 0.0306" rpy="0.6615 0.3861 -1.4329" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.7853981633974483" upper="0.5759586531581288" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/thumb_abd" type="revolute">
    <parent link="right_hand/thumb_tp" />
    <child link="right_hand/thumb_ap" />
    <origin xyz="-0.008 0.0 -0.0039" rpy="-1.2217304763960306 0.0 0.0" />
    <axis xyz="0.0 0.3420201433256687 0.9396926207859084" />
    <limit effort="1.0" velocity="10.0" lower="-0.3141592653589793" upper="0.9599310885968813" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/thumb_mcp" type="revolute">
    <parent link="right_hand/thumb_ap" />
    <child link="right_hand/thumb_pp" />
    <origin xyz="-0.028 0.0 0.0" rpy="-3.141592653589793 1.5707963267948966 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/thumb_dip" type="revolute">
    <parent link="right_hand/thumb_pp" />
    <child link="right_hand/thumb_dp" />
    <origin xyz="0.001 0.0 0.032" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/index_abd" type="revolute">
    <parent link="right_hand/carpals" />
    <child link="right_hand/index_ap" />
    <origin xyz="-0.0272 -0.0022 0.0694" rpy="1.6539 1.3873 -0.0043" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="0.5235987755982988" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/index_mcp" type="revolute">
    <parent link="right_hand/index_ap" />
    <child link="right_hand/index_pp" />
    <origin xyz="-0.0192 0.0 -0.001" rpy="0.0 -1.5707963267948966 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/index_pip" type="revolute">
    <parent link="right_hand/index_pp" />
    <child link="right_hand/index_dp" />
    <origin xyz="0.0015 0.0 0.037" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/middle_abd" type="revolute">
    <parent link="right_hand/carpals" />
    <child link="right_hand/middle_ap" />
    <origin xyz="-0.0057 -0.004 0.0785" rpy="1.5707963267948966 1.5682 0.0" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.47123889803846897" upper="0.47123889803846897" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/middle_mcp" type="revolute">
    <parent link="right_hand/middle_ap" />
    <child link="right_hand/middle_pp" />
    <origin xyz="-0.0199 0.0 -0.001" rpy="0.0 -1.5707963267948966 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/middle_pip" type="revolute">
    <parent link="right_hand/middle_pp" />
    <child link="right_hand/middle_dp" />
    <origin xyz="0.002 0.0 0.04" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/ring_abd" type="revolute">
    <parent link="right_hand/carpals" />
    <child link="right_hand/ring_ap" />
    <origin xyz="0.0153 -0.0032 0.0713" rpy="-1.5707963267948966 1.4251 -3.0543" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.47123889803846897" upper="0.47123889803846897" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/ring_mcp" type="revolute">
    <parent link="right_hand/ring_ap" />
    <child link="right_hand/ring_pp" />
    <origin xyz="-0.0199 0.0 -0.001" rpy="0.0 -1.5707963267948966 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/ring_pip" type="revolute">
    <parent link="right_hand/ring_pp" />
    <child link="right_hand/ring_dp" />
    <origin xyz="0.002 0.0 0.04" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/pinky_abd" type="revolute">
    <parent link="right_hand/carpals" />
    <child link="right_hand/pinky_ap" />
    <origin xyz="0.0356 0.0007 0.0621" rpy="-1.5295 1.2029 -2.912" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.5235987755982988" upper="0.5235987755982988" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/pinky_mcp" type="revolute">
    <parent link="right_hand/pinky_ap" />
    <child link="right_hand/pinky_pp" />
    <origin xyz="-0.0178 0.0 -0.001" rpy="0.0 -1.5707963267948966 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/pinky_pip" type="revolute">
    <parent link="right_hand/pinky_pp" />
    <child link="right_hand/pinky_dp" />
    <origin xyz="0.001 0.0 0.031" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325" />
    <dynamics damping="0.1" friction="0.001" />
  </joint>
  <joint name="right_hand/palm_joint" type="fixed">
    <parent link="right_hand/carpals" />
    <child link="right_hand/palm" />
    <origin xyz="0.0029207206078735166 -0.00037525582498988073 0.04454699847740542" rpy="1.5403698436459716 0.05838550527709439 3.141592653589793" />
  </joint>
  <joint name="right_hand/thumb_tip_joint" type="fixed">
    <parent link="right_hand/thumb_dp" />
    <child link="right_hand/thumb_tip" />
    <origin xyz="0.0 0.0 0.0305" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="right_hand/index_tip_joint" type="fixed">
    <parent link="right_hand/index_dp" />
    <child link="right_hand/index_tip" />
    <origin xyz="0.0 0.0 0.0433" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="right_hand/middle_tip_joint" type="fixed">
    <parent link="right_hand/middle_dp" />
    <child link="right_hand/middle_tip" />
    <origin xyz="0.0 0.0 0.0453" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="right_hand/ring_tip_joint" type="fixed">
    <parent link="right_hand/ring_dp" />
    <child link="right_hand/ring_tip" />
    <origin xyz="0.0 0.0 0.0453" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="right_hand/pinky_tip_joint" type="fixed">
    <parent link="right_hand/pinky_dp" />
    <child link="right_hand/pinky_tip" />
    <origin xyz="0.0 0.0 0.0383" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="right_hand/wrist_site_joint" type="fixed">
    <parent link="right_hand/carpals" />
    <child link="right_hand/wrist_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/thumb_cmc_site_joint" type="fixed">
    <parent link="right_hand/thumb_tp" />
    <child link="right_hand/thumb_cmc_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/thumb_abd_site_joint" type="fixed">
    <parent link="right_hand/thumb_ap" />
    <child link="right_hand/thumb_abd_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/thumb_mcp_site_joint" type="fixed">
    <parent link="right_hand/thumb_pp" />
    <child link="right_hand/thumb_mcp_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/thumb_dip_site_joint" type="fixed">
    <parent link="right_hand/thumb_dp" />
    <child link="right_hand/thumb_dip_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/index_abd_site_joint" type="fixed">
    <parent link="right_hand/index_ap" />
    <child link="right_hand/index_abd_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/index_mcp_site_joint" type="fixed">
    <parent link="right_hand/index_pp" />
    <child link="right_hand/index_mcp_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/index_pip_site_joint" type="fixed">
    <parent link="right_hand/index_dp" />
    <child link="right_hand/index_pip_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/middle_abd_site_joint" type="fixed">
    <parent link="right_hand/middle_ap" />
    <child link="right_hand/middle_abd_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/middle_mcp_site_joint" type="fixed">
    <parent link="right_hand/middle_pp" />
    <child link="right_hand/middle_mcp_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/middle_pip_site_joint" type="fixed">
    <parent link="right_hand/middle_dp" />
    <child link="right_hand/middle_pip_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/ring_abd_site_joint" type="fixed">
    <parent link="right_hand/ring_ap" />
    <child link="right_hand/ring_abd_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/ring_mcp_site_joint" type="fixed">
    <parent link="right_hand/ring_pp" />
    <child link="right_hand/ring_mcp_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/ring_pip_site_joint" type="fixed">
    <parent link="right_hand/ring_dp" />
    <child link="right_hand/ring_pip_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/pinky_abd_site_joint" type="fixed">
    <parent link="right_hand/pinky_ap" />
    <child link="right_hand/pinky_abd_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/pinky_mcp_site_joint" type="fixed">
    <parent link="right_hand/pinky_pp" />
    <child link="right_hand/pinky_mcp_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_hand/pinky_pip_site_joint" type="fixed">
    <parent link="right_hand/pinky_dp" />
    <child link="right_hand/pinky_pip_site" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="right_arm/hand_mount" type="fixed">
    <origin xyz="-0.008227915216 -0.01816215602 0.15" rpy="1.570796327 0 -3.041592654" />
    <parent link="right_arm/flange" />
    <child link="right_hand/forearm" />
  </joint>
</robot>
