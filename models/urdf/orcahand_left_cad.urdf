<?xml version='1.0' encoding='ASCII'?>
<robot name="orcahand_left">
  <link name="forearm">
    <inertial>
      <origin xyz="0.00992740361 -0.00270407572 2.71651789e-07" rpy="0.0 0.0 0.0"/>
      <mass value="0.65"/>
      <inertia ixx="0.00111966545" ixy="6.9781956e-07" ixz="8.19766676e-09" iyy="0.000896883896" iyz="-2.90105881e-08" izz="0.00109500594"/>
    </inertial>
    <visual name="forearm_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/forearm__structure.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="forearm_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/forearm__logo.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="forearm_collision_3_0">
      <geometry>
        <cylinder radius="0.0368988" length="0.07406840055306986"/>
      </geometry>
      <origin xyz="0.00901865 -0.0086026 0.0022223" rpy="-3.117500427888133 1.477517453857251 -1.5707963267948966"/>
    </collision>
    <collision name="forearm_collision_3_1">
      <geometry>
        <sphere radius="0.0368988"/>
      </geometry>
      <origin xyz="0.008126499999999998 -0.0454651 0.0056708" rpy="-3.117500427888133 1.477517453857251 -1.5707963267948966"/>
    </collision>
    <collision name="forearm_collision_3_2">
      <geometry>
        <sphere radius="0.0368988"/>
      </geometry>
      <origin xyz="0.0099108 0.028259899999999998 -0.0012262000000000002" rpy="-3.117500427888133 1.477517453857251 -1.5707963267948966"/>
    </collision>
  </link>
  <link name="tower">
    <inertial>
      <origin xyz="1.42724621e-09 0.000100126593 0.0138613229" rpy="0.0 0.0 0.0"/>
      <mass value="0.1857"/>
      <inertia ixx="0.000128679378" ixy="1.95728848e-09" ixz="-3.9162662e-12" iyy="0.000114256855" iyz="-3.11281708e-07" izz="0.000210027833"/>
    </inertial>
    <visual name="tower_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/tower__tower.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <collision name="tower_collision_2_0">
      <geometry>
        <cylinder radius="0.0326144" length="0.050346722074927575"/>
      </geometry>
      <origin xyz="0.00086425 -0.004119899999999999 0.014319700000000001" rpy="0.14275179536577925 -1.5702304549510369 1.5707963267948966"/>
    </collision>
    <collision name="tower_collision_2_1">
      <geometry>
        <sphere radius="0.0326144"/>
      </geometry>
      <origin xyz="-0.0027170999999999996 0.0207974 0.014305600000000002" rpy="0.14275179536577925 -1.5702304549510369 1.5707963267948966"/>
    </collision>
    <collision name="tower_collision_2_2">
      <geometry>
        <sphere radius="0.0326144"/>
      </geometry>
      <origin xyz="0.004445599999999999 -0.0290372 0.0143338" rpy="0.14275179536577925 -1.5702304549510369 1.5707963267948966"/>
    </collision>
  </link>
  <link name="carpals">
    <inertial>
      <origin xyz="-0.00508136811 0.0104246297 0.0459010512" rpy="0.0 0.0 0.0"/>
      <mass value="0.1354"/>
      <inertia ixx="4.51211332e-05" ixy="4.29523262e-07" ixz="-8.83345034e-06" iyy="7.90504627e-05" iyz="4.23354137e-06" izz="3.6923676e-05"/>
    </inertial>
    <visual name="carpals_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/carpals__core.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="carpals_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/carpals__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="carpals_collision_3_0">
      <geometry>
        <cylinder radius="0.015596" length="0.052920678579455115"/>
      </geometry>
      <origin xyz="-0.00618635 0.00975545 0.05121775" rpy="3.0817674909985153 -0.45777655332605266 -3.141592653589793"/>
    </collision>
    <collision name="carpals_collision_3_1">
      <geometry>
        <sphere radius="0.015596"/>
      </geometry>
      <origin xyz="0.005486999999999999 0.0081734 0.0749112" rpy="3.0817674909985153 -0.45777655332605266 -3.141592653589793"/>
    </collision>
    <collision name="carpals_collision_3_2">
      <geometry>
        <sphere radius="0.015596"/>
      </geometry>
      <origin xyz="-0.0178597 0.0113375 0.0275243" rpy="3.0817674909985153 -0.45777655332605266 -3.141592653589793"/>
    </collision>
  </link>
  <link name="thumb_tp">
    <inertial>
      <origin xyz="0.00238014462 -0.000893861663 -0.000777533322" rpy="0.0 0.0 0.0"/>
      <mass value="0.008"/>
      <inertia ixx="9.836454e-07" ixy="1.89101584e-08" ixz="4.59887842e-08" iyy="1.00348916e-06" iyz="-2.89676604e-10" izz="6.26758431e-07"/>
    </inertial>
    <visual name="thumb_tp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/thumb_tp__tp.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <collision name="thumb_tp_collision_1_0">
      <geometry>
        <cylinder radius="0.0097508" length="0.015583334339286955"/>
      </geometry>
      <origin xyz="0.0040153 0.0005899000000000001 -0.0010777499999999997" rpy="-3.065334812936083 0.21888813741661858 3.141592653589793"/>
    </collision>
    <collision name="thumb_tp_collision_1_1">
      <geometry>
        <sphere radius="0.0097508"/>
      </geometry>
      <origin xyz="0.0023283 0.0011835 0.0065059" rpy="-3.065334812936083 0.21888813741661858 3.141592653589793"/>
    </collision>
    <collision name="thumb_tp_collision_1_2">
      <geometry>
        <sphere radius="0.0097508"/>
      </geometry>
      <origin xyz="0.0057023 -3.6999999999999273e-06 -0.0086614" rpy="-3.065334812936083 0.21888813741661858 3.141592653589793"/>
    </collision>
  </link>
  <link name="thumb_ap">
    <inertial>
      <origin xyz="0.01397842 -3.02130715e-05 3.34958878e-05" rpy="0.0 0.0 0.0"/>
      <mass value="0.007"/>
      <inertia ixx="3.8990395e-07" ixy="-1.10526429e-09" ixz="-2.2247448e-08" iyy="8.20168971e-07" iyz="8.29282186e-09" izz="9.19094694e-07"/>
    </inertial>
    <visual name="thumb_ap_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/thumb_ap__ap.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <collision name="thumb_ap_collision_2_0">
      <geometry>
        <cylinder radius="0.0070238" length="0.024004530652982994"/>
      </geometry>
      <origin xyz="0.01668445 0.00016775 0.00010385" rpy="-0.013002078578973814 -1.5704255321030054 0.0"/>
    </collision>
    <collision name="thumb_ap_collision_2_1">
      <geometry>
        <sphere radius="0.0070238"/>
      </geometry>
      <origin xyz="0.0286857 1.1700000000000013e-05 9.94e-05" rpy="-0.013002078578973814 -1.5704255321030054 0.0"/>
    </collision>
    <collision name="thumb_ap_collision_2_2">
      <geometry>
        <sphere radius="0.0070238"/>
      </geometry>
      <origin xyz="0.0046831999999999985 0.0003238 0.0001083" rpy="-0.013002078578973814 -1.5704255321030054 0.0"/>
    </collision>
  </link>
  <link name="thumb_pp">
    <inertial>
      <origin xyz="-0.000779947515 -2.18787031e-07 0.016617522" rpy="0.0 0.0 0.0"/>
      <mass value="0.0105"/>
      <inertia ixx="1.74399896e-06" ixy="1.29562272e-11" ixz="1.89794888e-08" iyy="1.7210463e-06" iyz="-1.73884427e-11" izz="5.32134127e-07"/>
    </inertial>
    <visual name="thumb_pp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/thumb_pp__pp.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="thumb_pp_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/thumb_pp__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="thumb_pp_collision_3_0">
      <geometry>
        <cylinder radius="0.0063676" length="0.032868220552685845"/>
      </geometry>
      <origin xyz="-0.0014935 0.00017895 0.01757645" rpy="3.133721747687476 0.004290004077189956 3.141592653589793"/>
    </collision>
    <collision name="thumb_pp_collision_3_1">
      <geometry>
        <sphere radius="0.0063676"/>
      </geometry>
      <origin xyz="-0.001564 4.960000000000001e-05 0.0340099" rpy="3.133721747687476 0.004290004077189956 3.141592653589793"/>
    </collision>
    <collision name="thumb_pp_collision_3_2">
      <geometry>
        <sphere radius="0.0063676"/>
      </geometry>
      <origin xyz="-0.001423 0.0003083 0.0011429999999999982" rpy="3.133721747687476 0.004290004077189956 3.141592653589793"/>
    </collision>
  </link>
  <link name="thumb_dp">
    <inertial>
      <origin xyz="-0.000942546399 2.40910029e-05 0.0131190598" rpy="0.0 0.0 0.0"/>
      <mass value="0.0082"/>
      <inertia ixx="8.10056956e-07" ixy="-1.01895513e-09" ixz="-1.53497945e-08" iyy="7.76613302e-07" iyz="5.03321035e-09" izz="3.08913688e-07"/>
    </inertial>
    <visual name="thumb_dp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/thumb_dp__dp.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="thumb_dp_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/thumb_dp__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="thumb_dp_collision_3_0">
      <geometry>
        <cylinder radius="0.0067243" length="0.019548386840095015"/>
      </geometry>
      <origin xyz="-0.00225785 7.8e-06 0.0102909" rpy="0.024485285139147214 -0.055164138643066296 2.1717078498494256e-19"/>
    </collision>
    <collision name="thumb_dp_collision_3_1">
      <geometry>
        <sphere radius="0.0067243"/>
      </geometry>
      <origin xyz="-0.0017190999999999999 0.0002471 0.0005345000000000003" rpy="0.024485285139147214 -0.055164138643066296 2.1717078498494256e-19"/>
    </collision>
    <collision name="thumb_dp_collision_3_2">
      <geometry>
        <sphere radius="0.0067243"/>
      </geometry>
      <origin xyz="-0.0027966 -0.0002315 0.0200473" rpy="0.024485285139147214 -0.055164138643066296 2.1717078498494256e-19"/>
    </collision>
  </link>
  <link name="index_ap">
    <inertial>
      <origin xyz="0.0100804163 2.58631069e-05 -0.000519787323" rpy="0.0 0.0 0.0"/>
      <mass value="0.0046"/>
      <inertia ixx="2.609982e-07" ixy="1.5750641e-09" ixz="2.80976075e-08" iyy="3.86647107e-07" iyz="-6.20301527e-11" izz="4.56091771e-07"/>
    </inertial>
    <visual name="index_ap_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/index_ap__ap.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <collision name="index_ap_collision_1_0">
      <geometry>
        <cylinder radius="0.0067682" length="0.015838964205401814"/>
      </geometry>
      <origin xyz="0.01206915 -9.955000000000001e-05 -0.0005025" rpy="3.1411443919392394 1.4863343542136076 3.141592653589793"/>
    </collision>
    <collision name="index_ap_collision_1_1">
      <geometry>
        <sphere radius="0.0067682"/>
      </geometry>
      <origin xyz="0.004177900000000002 -0.00010310000000000001 0.0001655999999999999" rpy="3.1411443919392394 1.4863343542136076 3.141592653589793"/>
    </collision>
    <collision name="index_ap_collision_1_2">
      <geometry>
        <sphere radius="0.0067682"/>
      </geometry>
      <origin xyz="0.0199604 -9.6e-05 -0.0011706" rpy="3.1411443919392394 1.4863343542136076 3.141592653589793"/>
    </collision>
  </link>
  <link name="index_pp">
    <inertial>
      <origin xyz="-0.00171455787 -7.39650382e-05 0.0179533012" rpy="0.0 0.0 0.0"/>
      <mass value="0.0114"/>
      <inertia ixx="1.82151283e-06" ixy="1.15337887e-09" ixz="6.33710215e-08" iyy="1.8685696e-06" iyz="-1.06797745e-08" izz="5.73333156e-07"/>
    </inertial>
    <visual name="index_pp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/index_pp__pp.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="index_pp_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/index_pp__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="index_pp_collision_3_0">
      <geometry>
        <cylinder radius="0.0062028" length="0.038803287207529215"/>
      </geometry>
      <origin xyz="-0.00149555 -3.4250000000000006e-05 0.01850695" rpy="3.1352297476661324 -0.0002963726477235353 3.141592653589793"/>
    </collision>
    <collision name="index_pp_collision_3_1">
      <geometry>
        <sphere radius="0.0062028"/>
      </geometry>
      <origin xyz="-0.0014898 -0.00015769999999999998 0.0379082" rpy="3.1352297476661324 -0.0002963726477235353 3.141592653589793"/>
    </collision>
    <collision name="index_pp_collision_3_2">
      <geometry>
        <sphere radius="0.0062028"/>
      </geometry>
      <origin xyz="-0.0015013000000000001 8.919999999999999e-05 -0.0008943000000000006" rpy="3.1352297476661324 -0.0002963726477235353 3.141592653589793"/>
    </collision>
  </link>
  <link name="index_dp">
    <inertial>
      <origin xyz="5.58163787e-05 1.21759287e-05 0.0204265868" rpy="0.0 0.0 0.0"/>
      <mass value="0.0468"/>
      <inertia ixx="8.02755281e-06" ixy="-2.97310218e-09" ixz="-1.16819256e-06" iyy="8.47785617e-06" iyz="2.01258774e-08" izz="1.97634188e-06"/>
    </inertial>
    <visual name="index_dp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/index_dp__ip.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="index_dp_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/index_dp__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="index_dp_collision_3_0">
      <geometry>
        <cylinder radius="0.0067104" length="0.036749554842065775"/>
      </geometry>
      <origin xyz="-0.00037955 -0.0002869 0.0188433" rpy="3.1249331778032445 -0.13567161134524117 3.141592653589793"/>
    </collision>
    <collision name="index_dp_collision_3_1">
      <geometry>
        <sphere radius="0.0067104"/>
      </geometry>
      <origin xyz="0.0021053999999999995 -0.000593 0.0370467" rpy="3.1249331778032445 -0.13567161134524117 3.141592653589793"/>
    </collision>
    <collision name="index_dp_collision_3_2">
      <geometry>
        <sphere radius="0.0067104"/>
      </geometry>
      <origin xyz="-0.0028645 1.9200000000000033e-05 0.0006398999999999988" rpy="3.1249331778032445 -0.13567161134524117 3.141592653589793"/>
    </collision>
  </link>
  <link name="middle_ap">
    <inertial>
      <origin xyz="0.0107217531 6.29374496e-07 -0.000526287123" rpy="0.0 0.0 0.0"/>
      <mass value="0.0049"/>
      <inertia ixx="2.9267671e-07" ixy="5.98111418e-12" ixz="3.14792472e-08" iyy="4.38373954e-07" iyz="-3.6806246e-12" izz="5.06468618e-07"/>
    </inertial>
    <visual name="middle_ap_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/middle_ap__ap.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <collision name="middle_ap_collision_1_0">
      <geometry>
        <cylinder radius="0.0070392" length="0.016692544727212804"/>
      </geometry>
      <origin xyz="0.01211845 0.00012005 -0.00039925000000000003" rpy="3.1413470349553534 1.514927967005618 3.141592653589793"/>
    </collision>
    <collision name="middle_ap_collision_1_1">
      <geometry>
        <sphere radius="0.0070392"/>
      </geometry>
      <origin xyz="0.003785199999999999 0.000118 6.68e-05" rpy="3.1413470349553534 1.514927967005618 3.141592653589793"/>
    </collision>
    <collision name="middle_ap_collision_1_2">
      <geometry>
        <sphere radius="0.0070392"/>
      </geometry>
      <origin xyz="0.0204517 0.0001221 -0.0008653" rpy="3.1413470349553534 1.514927967005618 3.141592653589793"/>
    </collision>
  </link>
  <link name="middle_pp">
    <inertial>
      <origin xyz="-0.00189719159 -7.13628386e-05 0.0192230644" rpy="0.0 0.0 0.0"/>
      <mass value="0.0127"/>
      <inertia ixx="2.2648845e-06" ixy="1.29136613e-09" ixz="9.75121468e-08" iyy="2.34670991e-06" iyz="-1.22193807e-08" izz="6.61072207e-07"/>
    </inertial>
    <visual name="middle_pp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/middle_pp__pp.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="middle_pp_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/middle_pp__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="middle_pp_collision_3_0">
      <geometry>
        <cylinder radius="0.0063304" length="0.04102448468037106"/>
      </geometry>
      <origin xyz="-0.00175325 0.0002179 0.0199206" rpy="-0.005182294263124868 -0.02432234755815734 0.0"/>
    </collision>
    <collision name="middle_pp_collision_3_1">
      <geometry>
        <sphere radius="0.0063304"/>
      </geometry>
      <origin xyz="-0.0012544000000000001 0.0001116 -0.0005852999999999969" rpy="-0.005182294263124868 -0.02432234755815734 0.0"/>
    </collision>
    <collision name="middle_pp_collision_3_2">
      <geometry>
        <sphere radius="0.0063304"/>
      </geometry>
      <origin xyz="-0.0022521 0.0003242 0.0404265" rpy="-0.005182294263124868 -0.02432234755815734 0.0"/>
    </collision>
  </link>
  <link name="middle_dp">
    <inertial>
      <origin xyz="6.63768343e-05 1.14911185e-05 0.0204227703" rpy="0.0 0.0 0.0"/>
      <mass value="0.0467"/>
      <inertia ixx="8.02247688e-06" ixy="-3.18259533e-09" ixz="-1.16869262e-06" iyy="8.46954913e-06" iyz="2.01894424e-08" izz="1.97170172e-06"/>
    </inertial>
    <visual name="middle_dp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/middle_dp__ip.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="middle_dp_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/middle_dp__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="middle_dp_collision_3_0">
      <geometry>
        <cylinder radius="0.0066662" length="0.03661173639067123"/>
      </geometry>
      <origin xyz="-0.00039844999999999985 6.330000000000001e-05 0.01924815" rpy="3.136501368016819 -0.1342772553256557 3.141592653589793"/>
    </collision>
    <collision name="middle_dp_collision_3_1">
      <geometry>
        <sphere radius="0.0066662"/>
      </geometry>
      <origin xyz="0.0020521999999999997 -2.9899999999999995e-05 0.037389" rpy="3.136501368016819 -0.1342772553256557 3.141592653589793"/>
    </collision>
    <collision name="middle_dp_collision_3_2">
      <geometry>
        <sphere radius="0.0066662"/>
      </geometry>
      <origin xyz="-0.0028490999999999994 0.0001565 0.0011072999999999986" rpy="3.136501368016819 -0.1342772553256557 3.141592653589793"/>
    </collision>
  </link>
  <link name="ring_ap">
    <inertial>
      <origin xyz="0.0107217531 6.29374496e-07 -0.000526287123" rpy="0.0 0.0 0.0"/>
      <mass value="0.0049"/>
      <inertia ixx="2.9267671e-07" ixy="5.98111418e-12" ixz="3.14792472e-08" iyy="4.38373954e-07" iyz="-3.6806246e-12" izz="5.06468618e-07"/>
    </inertial>
    <visual name="ring_ap_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/ring_ap__ap.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <collision name="ring_ap_collision_1_0">
      <geometry>
        <cylinder radius="0.0073464" length="0.016186186153013316"/>
      </geometry>
      <origin xyz="0.0123395 -2.535e-05 -0.00056355" rpy="0.01548913513586416 -1.4879978627227313 2.621889144915303e-18"/>
    </collision>
    <collision name="ring_ap_collision_1_1">
      <geometry>
        <sphere radius="0.0073464"/>
      </geometry>
      <origin xyz="0.0204039 0.00010000000000000002 -0.0012328" rpy="0.01548913513586416 -1.4879978627227313 2.621889144915303e-18"/>
    </collision>
    <collision name="ring_ap_collision_1_2">
      <geometry>
        <sphere radius="0.0073464"/>
      </geometry>
      <origin xyz="0.0042751 -0.0001507 0.00010570000000000002" rpy="0.01548913513586416 -1.4879978627227313 2.621889144915303e-18"/>
    </collision>
  </link>
  <link name="ring_pp">
    <inertial>
      <origin xyz="-0.00189719159 -7.13628386e-05 0.0192230644" rpy="0.0 0.0 0.0"/>
      <mass value="0.0127"/>
      <inertia ixx="2.2648845e-06" ixy="1.29136613e-09" ixz="9.75121468e-08" iyy="2.34670991e-06" iyz="-1.22193807e-08" izz="6.61072207e-07"/>
    </inertial>
    <visual name="ring_pp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/ring_pp__pp.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="ring_pp_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/ring_pp__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="ring_pp_collision_3_0">
      <geometry>
        <cylinder radius="0.0063851" length="0.041347771427006796"/>
      </geometry>
      <origin xyz="-0.00171425 0.000262 0.01999675" rpy="3.128837085785396 0.023388608325243504 3.141592653589793"/>
    </collision>
    <collision name="ring_pp_collision_3_1">
      <geometry>
        <sphere radius="0.0063851"/>
      </geometry>
      <origin xyz="-0.0021977 -1.6999999999999871e-06 0.0406633" rpy="3.128837085785396 0.023388608325243504 3.141592653589793"/>
    </collision>
    <collision name="ring_pp_collision_3_2">
      <geometry>
        <sphere radius="0.0063851"/>
      </geometry>
      <origin xyz="-0.0012308000000000002 0.0005257 -0.0006697999999999982" rpy="3.128837085785396 0.023388608325243504 3.141592653589793"/>
    </collision>
  </link>
  <link name="ring_dp">
    <inertial>
      <origin xyz="6.63768343e-05 1.14911185e-05 0.0204227703" rpy="0.0 0.0 0.0"/>
      <mass value="0.0467"/>
      <inertia ixx="8.02247688e-06" ixy="-3.18259533e-09" ixz="-1.16869262e-06" iyy="8.46954913e-06" iyz="2.01894424e-08" izz="1.97170172e-06"/>
    </inertial>
    <visual name="ring_dp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/ring_dp__ip.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="ring_dp_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/ring_dp__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="ring_dp_collision_3_0">
      <geometry>
        <cylinder radius="0.0066694" length="0.03780028075266109"/>
      </geometry>
      <origin xyz="-0.00061435 3.6400000000000004e-05 0.018832949999999998" rpy="3.1379101329353682 -0.14290645840610547 3.141592653589793"/>
    </collision>
    <collision name="ring_dp_collision_3_1">
      <geometry>
        <sphere radius="0.0066694"/>
      </geometry>
      <origin xyz="0.0020774 -3.3199999999999994e-05 0.0375403" rpy="3.1379101329353682 -0.14290645840610547 3.141592653589793"/>
    </collision>
    <collision name="ring_dp_collision_3_2">
      <geometry>
        <sphere radius="0.0066694"/>
      </geometry>
      <origin xyz="-0.0033061 0.000106 0.00012559999999999655" rpy="3.1379101329353682 -0.14290645840610547 3.141592653589793"/>
    </collision>
  </link>
  <link name="pinky_ap">
    <inertial>
      <origin xyz="0.0088928316 1.1414377e-06 -0.000441764369" rpy="0.0 0.0 0.0"/>
      <mass value="0.0041"/>
      <inertia ixx="2.04704697e-07" ixy="8.37476238e-13" ixz="2.16756843e-08" iyy="2.94291183e-07" iyz="-5.55995818e-12" izz="3.53190558e-07"/>
    </inertial>
    <visual name="pinky_ap_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/pinky_ap__ap.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <collision name="pinky_ap_collision_1_0">
      <geometry>
        <cylinder radius="0.0064133" length="0.015209639450361733"/>
      </geometry>
      <origin xyz="0.0107908 -0.00017075 -0.0004574" rpy="3.141125844348126 1.5060816438964184 3.141592653589793"/>
    </collision>
    <collision name="pinky_ap_collision_1_1">
      <geometry>
        <sphere radius="0.0064133"/>
      </geometry>
      <origin xyz="0.0032019000000000006 -0.0001743 3.440000000000002e-05" rpy="3.141125844348126 1.5060816438964184 3.141592653589793"/>
    </collision>
    <collision name="pinky_ap_collision_1_2">
      <geometry>
        <sphere radius="0.0064133"/>
      </geometry>
      <origin xyz="0.0183797 -0.0001672 -0.0009492000000000001" rpy="3.141125844348126 1.5060816438964184 3.141592653589793"/>
    </collision>
  </link>
  <link name="pinky_pp">
    <inertial>
      <origin xyz="-0.00151392973 -5.38778763e-05 0.0155242589" rpy="0.0 0.0 0.0"/>
      <mass value="0.0081"/>
      <inertia ixx="9.66273672e-07" ixy="6.02529968e-10" ixz="2.3820145e-08" iyy="9.80019633e-07" iyz="-4.92941036e-09" izz="3.52919406e-07"/>
    </inertial>
    <visual name="pinky_pp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/pinky_pp__pp.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="pinky_pp_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/pinky_pp__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="pinky_pp_collision_3_0">
      <geometry>
        <cylinder radius="0.0054863" length="0.03367175561119438"/>
      </geometry>
      <origin xyz="-0.0014580499999999998 5.5499999999999994e-05 0.016933149999999998" rpy="0.003445030630191324 0.0018205287046102008 -8.470343509273754e-22"/>
    </collision>
    <collision name="pinky_pp_collision_3_1">
      <geometry>
        <sphere radius="0.0054863"/>
      </geometry>
      <origin xyz="-0.0014887 0.0001135 9.739999999999749e-05" rpy="0.003445030630191324 0.0018205287046102008 -8.470343509273754e-22"/>
    </collision>
    <collision name="pinky_pp_collision_3_2">
      <geometry>
        <sphere radius="0.0054863"/>
      </geometry>
      <origin xyz="-0.0014273999999999997 -2.5000000000000066e-06 0.0337689" rpy="0.003445030630191324 0.0018205287046102008 -8.470343509273754e-22"/>
    </collision>
  </link>
  <link name="pinky_dp">
    <inertial>
      <origin xyz="0.00104339843 1.15357091e-05 0.0172222577" rpy="0.0 0.0 0.0"/>
      <mass value="0.0332"/>
      <inertia ixx="3.96610479e-06" ixy="-1.59579887e-09" ixz="-8.50533358e-07" iyy="4.43663194e-06" iyz="1.17174381e-08" izz="1.34294441e-06"/>
    </inertial>
    <visual name="pinky_dp_visual_0_0">
      <geometry>
        <mesh filename="../meshes/left/pinky_dp__ip.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_20_21_23_100"/>
    </visual>
    <visual name="pinky_dp_visual_1_0">
      <geometry>
        <mesh filename="../meshes/left/pinky_dp__skin.stl"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="rgba_92_89_84_100"/>
    </visual>
    <collision name="pinky_dp_collision_3_0">
      <geometry>
        <cylinder radius="0.0061603" length="0.0302051475243873"/>
      </geometry>
      <origin xyz="0.0003200500000000001 7.35e-05 0.0160246" rpy="3.1377456176987337 -0.19579636944453394 -3.141592653589793"/>
    </collision>
    <collision name="pinky_dp_collision_3_1">
      <geometry>
        <sphere radius="0.0061603"/>
      </geometry>
      <origin xyz="0.0032582 1.5399999999999995e-05 0.0308385" rpy="3.1377456176987337 -0.19579636944453394 -3.141592653589793"/>
    </collision>
    <collision name="pinky_dp_collision_3_2">
      <geometry>
        <sphere radius="0.0061603"/>
      </geometry>
      <origin xyz="-0.0026181 0.0001316 0.0012106999999999986" rpy="3.1377456176987337 -0.19579636944453394 -3.141592653589793"/>
    </collision>
  </link>
  <link name="palm"/>
  <link name="thumb_tip"/>
  <link name="index_tip"/>
  <link name="middle_tip"/>
  <link name="ring_tip"/>
  <link name="pinky_tip"/>
  <link name="wrist_site"/>
  <link name="thumb_cmc_site"/>
  <link name="thumb_abd_site"/>
  <link name="thumb_mcp_site"/>
  <link name="thumb_dip_site"/>
  <link name="index_abd_site"/>
  <link name="index_mcp_site"/>
  <link name="index_pip_site"/>
  <link name="middle_abd_site"/>
  <link name="middle_mcp_site"/>
  <link name="middle_pip_site"/>
  <link name="ring_abd_site"/>
  <link name="ring_mcp_site"/>
  <link name="ring_pip_site"/>
  <link name="pinky_abd_site"/>
  <link name="pinky_mcp_site"/>
  <link name="pinky_pip_site"/>
  <joint name="tower_mount" type="fixed">
    <parent link="forearm"/>
    <child link="tower"/>
    <origin xyz="0.01 0.0523 0.0" rpy="-1.5707963267948966 -1.5707963267948966 0.0"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="tower"/>
    <child link="carpals"/>
    <origin xyz="0.0 0.0 0.04" rpy="-0.6108652381980153 -0.0 1.5707963267948966"/>
    <axis xyz="-1.0 -0.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-1.1344640137963142" upper="0.6108652381980153"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="thumb_cmc" type="revolute">
    <parent link="carpals"/>
    <child link="thumb_tp"/>
    <origin xyz="0.0284 0.011 0.0306" rpy="0.6615 -0.3861 1.4329"/>
    <axis xyz="0.0 -0.0 1.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.7853981633974483" upper="0.5759586531581288"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="thumb_abd" type="revolute">
    <parent link="thumb_tp"/>
    <child link="thumb_ap"/>
    <origin xyz="0.008 0.0 -0.0039" rpy="-1.2217304763960306 -0.0 0.0"/>
    <axis xyz="0.0 -0.3420201433256687 -0.9396926207859084"/>
    <limit effort="1.0" velocity="10.0" lower="-0.3141592653589793" upper="0.9599310885968813"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="thumb_mcp" type="revolute">
    <parent link="thumb_ap"/>
    <child link="thumb_pp"/>
    <origin xyz="0.028 0.0 0.0" rpy="-3.141592653589793 -1.5707963267948966 0.0"/>
    <axis xyz="0.0 1.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="thumb_dip" type="revolute">
    <parent link="thumb_pp"/>
    <child link="thumb_dp"/>
    <origin xyz="-0.001 0.0 0.032" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="index_abd" type="revolute">
    <parent link="carpals"/>
    <child link="index_ap"/>
    <origin xyz="0.0272 -0.0022 0.0694" rpy="1.6539 -1.3873 0.0043"/>
    <axis xyz="0.0 -0.0 1.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="0.5235987755982988"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="index_mcp" type="revolute">
    <parent link="index_ap"/>
    <child link="index_pp"/>
    <origin xyz="0.0192 0.0 -0.001" rpy="-0.0 1.5707963267948966 0.0"/>
    <axis xyz="0.0 1.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="index_pip" type="revolute">
    <parent link="index_pp"/>
    <child link="index_dp"/>
    <origin xyz="-0.0015 0.0 0.037" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="middle_abd" type="revolute">
    <parent link="carpals"/>
    <child link="middle_ap"/>
    <origin xyz="0.0057 -0.004 0.0785" rpy="1.5707963267948966 -1.5682 0.0"/>
    <axis xyz="0.0 -0.0 1.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.47123889803846897" upper="0.47123889803846897"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="middle_mcp" type="revolute">
    <parent link="middle_ap"/>
    <child link="middle_pp"/>
    <origin xyz="0.0199 0.0 -0.001" rpy="-0.0 1.5707963267948966 0.0"/>
    <axis xyz="0.0 1.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="middle_pip" type="revolute">
    <parent link="middle_pp"/>
    <child link="middle_dp"/>
    <origin xyz="-0.002 0.0 0.04" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="ring_abd" type="revolute">
    <parent link="carpals"/>
    <child link="ring_ap"/>
    <origin xyz="-0.0153 -0.0032 0.0713" rpy="-1.5707963267948966 -1.4251 3.0543"/>
    <axis xyz="0.0 -0.0 1.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.47123889803846897" upper="0.47123889803846897"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="ring_mcp" type="revolute">
    <parent link="ring_ap"/>
    <child link="ring_pp"/>
    <origin xyz="0.0199 0.0 -0.001" rpy="-0.0 1.5707963267948966 0.0"/>
    <axis xyz="0.0 1.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="ring_pip" type="revolute">
    <parent link="ring_pp"/>
    <child link="ring_dp"/>
    <origin xyz="-0.002 0.0 0.04" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="pinky_abd" type="revolute">
    <parent link="carpals"/>
    <child link="pinky_ap"/>
    <origin xyz="-0.0356 0.0007 0.0621" rpy="-1.5295 -1.2029 2.912"/>
    <axis xyz="0.0 -0.0 1.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.5235987755982988" upper="0.5235987755982988"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="pinky_mcp" type="revolute">
    <parent link="pinky_ap"/>
    <child link="pinky_pp"/>
    <origin xyz="0.0178 0.0 -0.001" rpy="-0.0 1.5707963267948966 0.0"/>
    <axis xyz="0.0 1.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.4363323129985824" upper="1.7453292519943295"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="pinky_pip" type="revolute">
    <parent link="pinky_pp"/>
    <child link="pinky_dp"/>
    <origin xyz="-0.001 0.0 0.031" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 -0.0"/>
    <limit effort="1.0" velocity="10.0" lower="-0.2617993877991494" upper="1.8675022996339325"/>
    <dynamics damping="0.1" friction="0.001"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="carpals"/>
    <child link="palm"/>
    <origin xyz="-0.0029207206078735166 -0.00037525582498988073 0.04454699847740542" rpy="1.5403698436459716 -0.05838550527709439 -3.141592653589793"/>
  </joint>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_dp"/>
    <child link="thumb_tip"/>
    <origin xyz="0.0 0.0 0.0305" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_dp"/>
    <child link="index_tip"/>
    <origin xyz="0.0 0.0 0.0433" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_dp"/>
    <child link="middle_tip"/>
    <origin xyz="0.0 0.0 0.0453" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_dp"/>
    <child link="ring_tip"/>
    <origin xyz="0.0 0.0 0.0453" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_dp"/>
    <child link="pinky_tip"/>
    <origin xyz="0.0 0.0 0.0383" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="wrist_site_joint" type="fixed">
    <parent link="carpals"/>
    <child link="wrist_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="thumb_cmc_site_joint" type="fixed">
    <parent link="thumb_tp"/>
    <child link="thumb_cmc_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="thumb_abd_site_joint" type="fixed">
    <parent link="thumb_ap"/>
    <child link="thumb_abd_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="thumb_mcp_site_joint" type="fixed">
    <parent link="thumb_pp"/>
    <child link="thumb_mcp_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="thumb_dip_site_joint" type="fixed">
    <parent link="thumb_dp"/>
    <child link="thumb_dip_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="index_abd_site_joint" type="fixed">
    <parent link="index_ap"/>
    <child link="index_abd_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="index_mcp_site_joint" type="fixed">
    <parent link="index_pp"/>
    <child link="index_mcp_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="index_pip_site_joint" type="fixed">
    <parent link="index_dp"/>
    <child link="index_pip_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="middle_abd_site_joint" type="fixed">
    <parent link="middle_ap"/>
    <child link="middle_abd_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="middle_mcp_site_joint" type="fixed">
    <parent link="middle_pp"/>
    <child link="middle_mcp_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="middle_pip_site_joint" type="fixed">
    <parent link="middle_dp"/>
    <child link="middle_pip_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="ring_abd_site_joint" type="fixed">
    <parent link="ring_ap"/>
    <child link="ring_abd_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="ring_mcp_site_joint" type="fixed">
    <parent link="ring_pp"/>
    <child link="ring_mcp_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="ring_pip_site_joint" type="fixed">
    <parent link="ring_dp"/>
    <child link="ring_pip_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="pinky_abd_site_joint" type="fixed">
    <parent link="pinky_ap"/>
    <child link="pinky_abd_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="pinky_mcp_site_joint" type="fixed">
    <parent link="pinky_pp"/>
    <child link="pinky_mcp_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="pinky_pip_site_joint" type="fixed">
    <parent link="pinky_dp"/>
    <child link="pinky_pip_site"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <material name="rgba_20_21_23_100">
    <color rgba="0.2 0.21 0.23 1.0"/>
  </material>
  <material name="rgba_92_89_84_100">
    <color rgba="0.92 0.89 0.84 1.0"/>
  </material>
</robot>
