<mujoco model="cube_left">
  <compiler autolimits="true" angle="radian" meshdir="../../meshes/left" />
  <option timestep="0.002" integrator="implicitfast">
    <flag island="disable" />
  </option>
  <visual>
    <global offwidth="640" offheight="480" />
    <quality shadowsize="0" offsamples="0" />
    <headlight ambient="0.35 0.35 0.35" diffuse="0.45 0.45 0.45" specular="0 0 0" />
  </visual>
  <default>
    <joint armature="0.001" damping="0.1" />
    <geom condim="3" friction="1 0.005 0.001" />
    <position forcerange="-1 1" kp="2" />
    <default class="visual">
      <geom contype="0" conaffinity="0" group="2" density="0" />
    </default>
    <default class="collision">
      <geom contype="1" conaffinity="3" group="3" />
    </default>
    <default class="structure">
      <geom contype="8" conaffinity="2" group="3" />
    </default>
    <default class="off">
      <geom contype="0" conaffinity="0" group="5" density="0" />
    </default>
    <default class="frame">
      <site group="4" size="0.004" rgba="0.9 0.2 0.2 1" />
    </default>
  </default>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.62 0.72 0.82" rgb2="0.95 0.96 0.98" width="32" height="32" />
    <texture name="grid" type="2d" builtin="checker" rgb1="0.36 0.38 0.42" rgb2="0.3 0.32 0.36" width="64" height="64" />
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0" />
    <mesh name="forearm__structure" file="forearm__structure.stl" />
    <mesh name="forearm__logo" file="forearm__logo.stl" />
    <mesh name="forearm__convex_0" file="forearm__convex_0.stl" />
    <mesh name="forearm__convex_1" file="forearm__convex_1.stl" />
    <mesh name="forearm__convex_2" file="forearm__convex_2.stl" />
    <mesh name="forearm__convex_3" file="forearm__convex_3.stl" />
    <mesh name="tower__tower" file="tower__tower.stl" />
    <mesh name="tower__convex_0" file="tower__convex_0.stl" />
    <mesh name="tower__convex_1" file="tower__convex_1.stl" />
    <mesh name="carpals__core" file="carpals__core.stl" />
    <mesh name="carpals__skin" file="carpals__skin.stl" />
    <mesh name="carpals__convex_0" file="carpals__convex_0.stl" />
    <mesh name="carpals__convex_1" file="carpals__convex_1.stl" />
    <mesh name="carpals__convex_2" file="carpals__convex_2.stl" />
    <mesh name="carpals__convex_3" file="carpals__convex_3.stl" />
    <mesh name="carpals__convex_4" file="carpals__convex_4.stl" />
    <mesh name="carpals__convex_5" file="carpals__convex_5.stl" />
    <mesh name="thumb_tp__tp" file="thumb_tp__tp.stl" />
    <mesh name="thumb_tp__convex_0" file="thumb_tp__convex_0.stl" />
    <mesh name="thumb_tp__convex_1" file="thumb_tp__convex_1.stl" />
    <mesh name="thumb_ap__ap" file="thumb_ap__ap.stl" />
    <mesh name="thumb_ap__convex_0" file="thumb_ap__convex_0.stl" />
    <mesh name="thumb_ap__convex_1" file="thumb_ap__convex_1.stl" />
    <mesh name="thumb_pp__pp" file="thumb_pp__pp.stl" />
    <mesh name="thumb_pp__skin" file="thumb_pp__skin.stl" />
    <mesh name="thumb_pp__convex_0" file="thumb_pp__convex_0.stl" />
    <mesh name="thumb_pp__convex_1" file="thumb_pp__convex_1.stl" />
    <mesh name="thumb_pp__convex_2" file="thumb_pp__convex_2.stl" />
    <mesh name="thumb_pp__convex_3" file="thumb_pp__convex_3.stl" />
    <mesh name="thumb_pp__convex_4" file="thumb_pp__convex_4.stl" />
    <mesh name="thumb_pp__convex_5" file="thumb_pp__convex_5.stl" />
    <mesh name="thumb_dp__dp" file="thumb_dp__dp.stl" />
    <mesh name="thumb_dp__skin" file="thumb_dp__skin.stl" />
    <mesh name="thumb_dp__convex_0" file="thumb_dp__convex_0.stl" />
    <mesh name="thumb_dp__convex_1" file="thumb_dp__convex_1.stl" />
    <mesh name="thumb_dp__convex_2" file="thumb_dp__convex_2.stl" />
    <mesh name="thumb_dp__convex_3" file="thumb_dp__convex_3.stl" />
    <mesh name="thumb_dp__convex_4" file="thumb_dp__convex_4.stl" />
    <mesh name="thumb_dp__convex_5" file="thumb_dp__convex_5.stl" />
    <mesh name="index_ap__ap" file="index_ap__ap.stl" />
    <mesh name="index_ap__convex_0" file="index_ap__convex_0.stl" />
    <mesh name="index_ap__convex_1" file="index_ap__convex_1.stl" />
    <mesh name="index_ap__convex_2" file="index_ap__convex_2.stl" />
    <mesh name="index_pp__pp" file="index_pp__pp.stl" />
    <mesh name="index_pp__skin" file="index_pp__skin.stl" />
    <mesh name="index_pp__convex_0" file="index_pp__convex_0.stl" />
    <mesh name="index_pp__convex_1" file="index_pp__convex_1.stl" />
    <mesh name="index_pp__convex_2" file="index_pp__convex_2.stl" />
    <mesh name="index_pp__convex_3" file="index_pp__convex_3.stl" />
    <mesh name="index_pp__convex_4" file="index_pp__convex_4.stl" />
    <mesh name="index_pp__convex_5" file="index_pp__convex_5.stl" />
    <mesh name="index_dp__ip" file="index_dp__ip.stl" />
    <mesh name="index_dp__skin" file="index_dp__skin.stl" />
    <mesh name="index_dp__convex_0" file="index_dp__convex_0.stl" />
    <mesh name="index_dp__convex_1" file="index_dp__convex_1.stl" />
    <mesh name="index_dp__convex_2" file="index_dp__convex_2.stl" />
    <mesh name="index_dp__convex_3" file="index_dp__convex_3.stl" />
    <mesh name="index_dp__convex_4" file="index_dp__convex_4.stl" />
    <mesh name="index_dp__convex_5" file="index_dp__convex_5.stl" />
    <mesh name="middle_ap__ap" file="middle_ap__ap.stl" />
    <mesh name="middle_ap__convex_0" file="middle_ap__convex_0.stl" />
    <mesh name="middle_ap__convex_1" file="middle_ap__convex_1.stl" />
    <mesh name="middle_ap__convex_2" file="middle_ap__convex_2.stl" />
    <mesh name="middle_pp__pp" file="middle_pp__pp.stl" />
    <mesh name="middle_pp__skin" file="middle_pp__skin.stl" />
    <mesh name="middle_pp__convex_0" file="middle_pp__convex_0.stl" />
    <mesh name="middle_pp__convex_1" file="middle_pp__convex_1.stl" />
    <mesh name="middle_pp__convex_2" file="middle_pp__convex_2.stl" />
    <mesh name="middle_pp__convex_3" file="middle_pp__convex_3.stl" />
    <mesh name="middle_pp__convex_4" file="middle_pp__convex_4.stl" />
    <mesh name="middle_pp__convex_5" file="middle_pp__convex_5.stl" />
    <mesh name="middle_dp__ip" file="middle_dp__ip.stl" />
    <mesh name="middle_dp__skin" file="middle_dp__skin.stl" />
    <mesh name="middle_dp__convex_0" file="middle_dp__convex_0.stl" />
    <mesh name="middle_dp__convex_1" file="middle_dp__convex_1.stl" />
    <mesh name="middle_dp__convex_2" file="middle_dp__convex_2.stl" />
    <mesh name="middle_dp__convex_3" file="middle_dp__convex_3.stl" />
    <mesh name="middle_dp__convex_4" file="middle_dp__convex_4.stl" />
    <mesh name="middle_dp__convex_5" file="middle_dp__convex_5.stl" />
    <mesh name="ring_ap__ap" file="ring_ap__ap.stl" />
    <mesh name="ring_ap__convex_0" file="ring_ap__convex_0.stl" />
    <mesh name="ring_ap__convex_1" file="ring_ap__convex_1.stl" />
    <mesh name="ring_ap__convex_2" file="ring_ap__convex_2.stl" />
    <mesh name="ring_pp__pp" file="ring_pp__pp.stl" />
    <mesh name="ring_pp__skin" file="ring_pp__skin.stl" />
    <mesh name="ring_pp__convex_0" file="ring_pp__convex_0.stl" />
    <mesh name="ring_pp__convex_1" file="ring_pp__convex_1.stl" />
    <mesh name="ring_pp__convex_2" file="ring_pp__convex_2.stl" />
    <mesh name="ring_pp__convex_3" file="ring_pp__convex_3.stl" />
    <mesh name="ring_pp__convex_4" file="ring_pp__convex_4.stl" />
    <mesh name="ring_pp__convex_5" file="ring_pp__convex_5.stl" />
    <mesh name="ring_dp__ip" file="ring_dp__ip.stl" />
    <mesh name="ring_dp__skin" file="ring_dp__skin.stl" />
    <mesh name="ring_dp__convex_0" file="ring_dp__convex_0.stl" />
    <mesh name="ring_dp__convex_1" file="ring_dp__convex_1.stl" />
    <mesh name="ring_dp__convex_2" file="ring_dp__convex_2.stl" />
    <mesh name="ring_dp__convex_3" file="ring_dp__convex_3.stl" />
    <mesh name="ring_dp__convex_4" file="ring_dp__convex_4.stl" />
    <mesh name="ring_dp__convex_5" file="ring_dp__convex_5.stl" />
    <mesh name="pinky_ap__ap" file="pinky_ap__ap.stl" />
    <mesh name="pinky_ap__convex_0" file="pinky_ap__convex_0.stl" />
    <mesh name="pinky_ap__convex_1" file="pinky_ap__convex_1.stl" />
    <mesh name="pinky_ap__convex_2" file="pinky_ap__convex_2.stl" />
    <mesh name="pinky_pp__pp" file="pinky_pp__pp.stl" />
    <mesh name="pinky_pp__skin" file="pinky_pp__skin.stl" />
    <mesh name="pinky_pp__convex_0" file="pinky_pp__convex_0.stl" />
    <mesh name="pinky_pp__convex_1" file="pinky_pp__convex_1.stl" />
    <mesh name="pinky_pp__convex_2" file="pinky_pp__convex_2.stl" />
    <mesh name="pinky_pp__convex_3" file="pinky_pp__convex_3.stl" />
    <mesh name="pinky_pp__convex_4" file="pinky_pp__convex_4.stl" />
    <mesh name="pinky_pp__convex_5" file="pinky_pp__convex_5.stl" />
    <mesh name="pinky_dp__ip" file="pinky_dp__ip.stl" />
    <mesh name="pinky_dp__skin" file="pinky_dp__skin.stl" />
    <mesh name="pinky_dp__convex_0" file="pinky_dp__convex_0.stl" />
    <mesh name="pinky_dp__convex_1" file="pinky_dp__convex_1.stl" />
    <mesh name="pinky_dp__convex_2" file="pinky_dp__convex_2.stl" />
    <mesh name="pinky_dp__convex_3" file="pinky_dp__convex_3.stl" />
    <mesh name="pinky_dp__convex_4" file="pinky_dp__convex_4.stl" />
    <mesh name="pinky_dp__convex_5" file="pinky_dp__convex_5.stl" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" contype="4" conaffinity="2" group="0" size="0.6 0.6 0.02" material="floor" />
    <light name="key" directional="true" castshadow="false" pos="0.1 -0.2 0.9" dir="-0.1 0.2 -1" diffuse="0.55 0.55 0.55" specular="0.1 0.1 0.1" />
    <camera name="top" fovy="45" pos="0.015 0 0.49" quat="0.707106781187 0 0 -0.707106781187" />
    <body name="forearm" pos="-0.136974903704 0.000918125860427 0.156206478416" quat="0.0104384070203 0.727360780658 0.686086634396 0.0110663690246">
      <inertial pos="0.01 -0.055 0.00210365853659" mass="0.65" fullinertia="0.00220913956041 0.000643915779918 0.00232116849593 0 0 0" />
      <geom name="forearm_visual_0" class="visual" type="mesh" mesh="forearm__structure" rgba="0.2 0.21 0.23 1" />
      <geom name="forearm_visual_1" class="visual" type="mesh" mesh="forearm__logo" rgba="0.92 0.89 0.84 1" />
      <geom name="forearm_legacy_0" class="structure" type="box" size="0.042 0.095 0.033" pos="0.01 -0.055 0" rgba="0.16 0.17 0.19 1" />
      <geom name="forearm_primitive_0" class="off" type="capsule" size="0.0368988 0.0370342002765" pos="0.00901865 -0.0086026 0.0022223" quat="0.482407643122 -0.516994067526 0.528465183491 0.469813313815" rgba="0.92 0.89 0.84 1" />
      <geom name="forearm_convex_0" class="off" type="mesh" mesh="forearm__convex_0" rgba="0.92 0.89 0.84 1" />
      <geom name="forearm_convex_1" class="off" type="mesh" mesh="forearm__convex_1" rgba="0.92 0.89 0.84 1" />
      <geom name="forearm_convex_2" class="off" type="mesh" mesh="forearm__convex_2" rgba="0.92 0.89 0.84 1" />
      <geom name="forearm_convex_3" class="off" type="mesh" mesh="forearm__convex_3" rgba="0.92 0.89 0.84 1" />
      <geom name="forearm_mesh_2" class="off" type="mesh" mesh="forearm__structure" rgba="0.92 0.89 0.84 1" />
      <geom name="forearm_mesh_3" class="off" type="mesh" mesh="forearm__logo" rgba="0.92 0.89 0.84 1" />
      <body name="tower" pos="0.01 0.0523 0" quat="0.5 -0.5 -0.5 -0.5">
        <inertial pos="0 0 0.0193531675449" mass="0.1857" fullinertia="0.000108428569757 6.18499512406e-05 9.2709992042e-05 0 0 0" />
        <geom name="tower_visual_0" class="visual" type="mesh" mesh="tower__tower" rgba="0.2 0.21 0.23 1" />
        <geom name="tower_legacy_0" class="structure" type="box" size="0.03 0.016 0.022" pos="0 0 0.0117" quat="0.5 0.5 0.5 0.5" rgba="0.8 0.77 0.72 1" />
        <geom name="tower_primitive_0" class="off" type="capsule" size="0.0326144 0.0251733610375" pos="0.00086425 -0.0041199 0.0143197" quat="0.463220434574 0.534253525017 -0.462918041399 0.534515562867" rgba="0.92 0.89 0.84 1" />
        <geom name="tower_convex_0" class="off" type="mesh" mesh="tower__convex_0" rgba="0.92 0.89 0.84 1" />
        <geom name="tower_convex_1" class="off" type="mesh" mesh="tower__convex_1" rgba="0.92 0.89 0.84 1" />
        <geom name="tower_mesh_1" class="off" type="mesh" mesh="tower__tower" rgba="0.92 0.89 0.84 1" />
        <body name="carpals" pos="0 0 0.04" quat="0.674379723207 -0.212631109972 -0.212631109972 0.674379723207">
          <joint name="wrist" type="hinge" axis="-1 0 0" range="-1.1844640138 0.660865238198" />
          <inertial pos="-0.00369848267483 -0.00232693429343 0.0395447060515" mass="0.1354" fullinertia="6.04627168848e-05 0.000130216334133 8.29278540822e-05 2.65745989476e-07 3.68896113105e-07 -1.56559677014e-08" />
          <geom name="carpals_visual_0" class="visual" type="mesh" mesh="carpals__core" rgba="0.2 0.21 0.23 1" />
          <geom name="carpals_visual_1" class="visual" type="mesh" mesh="carpals__skin" rgba="0.92 0.89 0.84 1" />
          <geom name="carpals_legacy_0" class="collision" type="box" size="0.043 0.0115 0.029" pos="-0.004 -0.001 0.038" rgba="0.92 0.89 0.84 1" />
          <geom name="carpals_primitive_0" class="off" type="capsule" size="0.015596 0.0264603392897" pos="-0.00618635 0.00975545 0.05121775" quat="0.226793434249 -0.00678600111318 -0.973483560465 -0.0291280942363" rgba="0.92 0.89 0.84 1" />
          <geom name="carpals_convex_0" class="off" type="mesh" mesh="carpals__convex_0" rgba="0.92 0.89 0.84 1" />
          <geom name="carpals_convex_1" class="off" type="mesh" mesh="carpals__convex_1" rgba="0.92 0.89 0.84 1" />
          <geom name="carpals_convex_2" class="off" type="mesh" mesh="carpals__convex_2" rgba="0.92 0.89 0.84 1" />
          <geom name="carpals_convex_3" class="off" type="mesh" mesh="carpals__convex_3" rgba="0.92 0.89 0.84 1" />
          <geom name="carpals_convex_4" class="off" type="mesh" mesh="carpals__convex_4" rgba="0.92 0.89 0.84 1" />
          <geom name="carpals_convex_5" class="off" type="mesh" mesh="carpals__convex_5" rgba="0.92 0.89 0.84 1" />
          <geom name="carpals_mesh_2" class="off" type="mesh" mesh="carpals__core" rgba="0.92 0.89 0.84 1" />
          <geom name="carpals_mesh_3" class="off" type="mesh" mesh="carpals__skin" rgba="0.92 0.89 0.84 1" />
          <site name="palm" class="frame" pos="-0.00292072060787 -0.00037525582499 0.0445469984774" quat="0.0203230921287 -0.0209510541331 -0.695971319504 -0.717476095549" />
          <site name="wrist_site" class="frame" />
          <body name="thumb_tp" pos="0.0284 0.011 0.0306" quat="0.659100436104 0.3595231678 0.0724645374751 0.656565760416">
            <joint name="thumb_cmc" type="hinge" axis="0 0 1" range="-0.835398163397 0.625958653158" />
            <inertial pos="0.00221155988283 0 -0.00152524547217" mass="0.008" fullinertia="2.09896161722e-07 3.10647905057e-07 3.27238789005e-07 0 4.12059900438e-08 0" />
            <geom name="thumb_tp_visual_0" class="visual" type="mesh" mesh="thumb_tp__tp" rgba="0.2 0.21 0.23 1" />
            <geom name="thumb_tp_primitive_0" class="off" type="capsule" size="0.0097508 0.00779166716964" pos="0.0040153 0.0005899 -0.00107775" quat="0.109146325257 0.00416364946002 0.993294502908 -0.0378916112012" rgba="0.92 0.89 0.84 1" />
            <geom name="thumb_tp_convex_0" class="off" type="mesh" mesh="thumb_tp__convex_0" rgba="0.92 0.89 0.84 1" />
            <geom name="thumb_tp_convex_1" class="off" type="mesh" mesh="thumb_tp__convex_1" rgba="0.92 0.89 0.84 1" />
            <geom name="thumb_tp_mesh_1" class="off" type="mesh" mesh="thumb_tp__tp" rgba="0.92 0.89 0.84 1" />
            <site name="thumb_cmc_site" class="frame" />
            <body name="thumb_ap" pos="0.008 0 -0.0039" quat="0.819152044289 -0.573576436351 0 0">
              <joint name="thumb_abd" type="hinge" axis="0 -0.342020143326 -0.939692620786" range="-0.364159265359 1.0099310886" />
              <inertial pos="0.014 0 0" mass="0.007" fullinertia="2.16851195876e-07 1.01164045704e-06 1.01164045704e-06 0 0 0" />
              <geom name="thumb_ap_visual_0" class="visual" type="mesh" mesh="thumb_ap__ap" rgba="0.2 0.21 0.23 1" />
              <geom name="thumb_ap_legacy_0" class="collision" type="capsule" size="0.0081 0.014" pos="0.014 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.8 0.77 0.72 1" />
              <geom name="thumb_ap_primitive_0" class="off" type="capsule" size="0.0070238 0.0120022653265" pos="0.01668445 0.00016775 0.00010385" quat="0.707222919629 -0.00459774875945 -0.70696073373 -0.00459604425461" rgba="0.92 0.89 0.84 1" />
              <geom name="thumb_ap_convex_0" class="off" type="mesh" mesh="thumb_ap__convex_0" rgba="0.92 0.89 0.84 1" />
              <geom name="thumb_ap_convex_1" class="off" type="mesh" mesh="thumb_ap__convex_1" rgba="0.92 0.89 0.84 1" />
              <geom name="thumb_ap_mesh_1" class="off" type="mesh" mesh="thumb_ap__ap" rgba="0.92 0.89 0.84 1" />
              <site name="thumb_abd_site" class="frame" />
              <body name="thumb_pp" pos="0.028 0 0" quat="0 -0.707106781187 0 -0.707106781187">
                <joint name="thumb_mcp" type="hinge" axis="0 1 0" range="-0.486332312999 1.79532925199" />
                <inertial pos="-0.000439669718288 0 0.0179305690148" mass="0.0105" fullinertia="2.02773302262e-06 2.01357249327e-06 3.90776047676e-07 0 3.33798428299e-08 0" />
                <geom name="thumb_pp_visual_0" class="visual" type="mesh" mesh="thumb_pp__pp" rgba="0.2 0.21 0.23 1" />
                <geom name="thumb_pp_visual_1" class="visual" type="mesh" mesh="thumb_pp__skin" rgba="0.92 0.89 0.84 1" />
                <geom name="thumb_pp_legacy_0" class="collision" type="capsule" size="0.009 0.0160078105936" pos="-0.0005 0 0.016" quat="0.999878011581 0 -0.0156192815603 0" rgba="0.92 0.89 0.84 1" />
                <geom name="thumb_pp_primitive_0" class="off" type="capsule" size="0.0063676 0.0164341102763" pos="-0.0014935 0.00017895 0.01757645" quat="0.00214498378309 -8.44152633958e-06 0.999989955617 0.00393543373904" rgba="0.92 0.89 0.84 1" />
                <geom name="thumb_pp_convex_0" class="off" type="mesh" mesh="thumb_pp__convex_0" rgba="0.92 0.89 0.84 1" />
                <geom name="thumb_pp_convex_1" class="off" type="mesh" mesh="thumb_pp__convex_1" rgba="0.92 0.89 0.84 1" />
                <geom name="thumb_pp_convex_2" class="off" type="mesh" mesh="thumb_pp__convex_2" rgba="0.92 0.89 0.84 1" />
                <geom name="thumb_pp_convex_3" class="off" type="mesh" mesh="thumb_pp__convex_3" rgba="0.92 0.89 0.84 1" />
                <geom name="thumb_pp_convex_4" class="off" type="mesh" mesh="thumb_pp__convex_4" rgba="0.92 0.89 0.84 1" />
                <geom name="thumb_pp_convex_5" class="off" type="mesh" mesh="thumb_pp__convex_5" rgba="0.92 0.89 0.84 1" />
                <geom name="thumb_pp_mesh_2" class="off" type="mesh" mesh="thumb_pp__pp" rgba="0.92 0.89 0.84 1" />
                <geom name="thumb_pp_mesh_3" class="off" type="mesh" mesh="thumb_pp__skin" rgba="0.92 0.89 0.84 1" />
                <site name="thumb_mcp_site" class="frame" />
                <body name="thumb_dp" pos="-0.001 0 0.032">
                  <joint name="thumb_dip" type="hinge" axis="0 1 0" range="-0.311799387799 1.91750229963" />
                  <inertial pos="0.000542427605691 0 0.0123462869539" mass="0.0082" fullinertia="9.4900122227e-07 9.62156227353e-07 3.00033379333e-07 0 -3.87133006714e-08 0" />
                  <geom name="thumb_dp_visual_0" class="visual" type="mesh" mesh="thumb_dp__dp" rgba="0.2 0.21 0.23 1" />
                  <geom name="thumb_dp_visual_1" class="visual" type="mesh" mesh="thumb_dp__skin" rgba="0.92 0.89 0.84 1" />
                  <geom name="thumb_dp_legacy_0" class="collision" type="capsule" size="0.009 0.01075" pos="0 0 0.01075" rgba="0.92 0.89 0.84 1" />
                  <geom name="thumb_dp_primitive_0" class="off" type="capsule" size="0.0067243 0.00977419342005" pos="-0.00225785 7.8e-06 0.0102909" quat="0.999544727133 0.0122376802366 -0.0275765054395 0.000337626167644" rgba="0.92 0.89 0.84 1" />
                  <geom name="thumb_dp_convex_0" class="off" type="mesh" mesh="thumb_dp__convex_0" rgba="0.92 0.89 0.84 1" />
                  <geom name="thumb_dp_convex_1" class="off" type="mesh" mesh="thumb_dp__convex_1" rgba="0.92 0.89 0.84 1" />
                  <geom name="thumb_dp_convex_2" class="off" type="mesh" mesh="thumb_dp__convex_2" rgba="0.92 0.89 0.84 1" />
                  <geom name="thumb_dp_convex_3" class="off" type="mesh" mesh="thumb_dp__convex_3" rgba="0.92 0.89 0.84 1" />
                  <geom name="thumb_dp_convex_4" class="off" type="mesh" mesh="thumb_dp__convex_4" rgba="0.92 0.89 0.84 1" />
                  <geom name="thumb_dp_convex_5" class="off" type="mesh" mesh="thumb_dp__convex_5" rgba="0.92 0.89 0.84 1" />
                  <geom name="thumb_dp_mesh_2" class="off" type="mesh" mesh="thumb_dp__dp" rgba="0.92 0.89 0.84 1" />
                  <geom name="thumb_dp_mesh_3" class="off" type="mesh" mesh="thumb_dp__skin" rgba="0.92 0.89 0.84 1" />
                  <site name="thumb_tip" class="frame" pos="0 0 0.0305" />
                  <site name="thumb_dip_site" class="frame" />
                </body>
              </body>
            </body>
          </body>
          <body name="index_ap" pos="0.0272 -0.0022 0.0694" quat="0.519639248718 0.566752470967 -0.431699902804 0.471595040011">
            <joint name="index_abd" type="hinge" axis="0 0 1" range="-0.486332312999 0.573598775598" />
            <inertial pos="0.0121600527738 0 -0.00063333608197" mass="0.0046" fullinertia="1.37297430478e-07 4.11906879759e-07 4.28868113822e-07 0 1.52272797307e-08 0" />
            <geom name="index_ap_visual_0" class="visual" type="mesh" mesh="index_ap__ap" rgba="0.2 0.21 0.23 1" />
            <geom name="index_ap_primitive_0" class="off" type="capsule" size="0.0067682 0.0079194821027" pos="0.01206915 -9.955e-05 -0.0005025" quat="0.676623369544 -0.000151652156757 0.736329250778 0.000165034085416" rgba="0.92 0.89 0.84 1" />
            <geom name="index_ap_convex_0" class="off" type="mesh" mesh="index_ap__convex_0" rgba="0.92 0.89 0.84 1" />
            <geom name="index_ap_convex_1" class="off" type="mesh" mesh="index_ap__convex_1" rgba="0.92 0.89 0.84 1" />
            <geom name="index_ap_convex_2" class="off" type="mesh" mesh="index_ap__convex_2" rgba="0.92 0.89 0.84 1" />
            <geom name="index_ap_mesh_1" class="off" type="mesh" mesh="index_ap__ap" rgba="0.92 0.89 0.84 1" />
            <site name="index_abd_site" class="frame" />
            <body name="index_pp" pos="0.0192 0 -0.001" quat="0.707106781187 0 0.707106781187 0">
              <joint name="index_mcp" type="hinge" axis="0 1 0" range="-0.486332312999 1.79532925199" />
              <inertial pos="-0.00083214887036 0 0.0205263388022" mass="0.0114" fullinertia="2.77258961207e-06 2.75888327188e-06 4.76995323379e-07 0 9.32178401481e-08 0" />
              <geom name="index_pp_visual_0" class="visual" type="mesh" mesh="index_pp__pp" rgba="0.2 0.21 0.23 1" />
              <geom name="index_pp_visual_1" class="visual" type="mesh" mesh="index_pp__skin" rgba="0.92 0.89 0.84 1" />
              <geom name="index_pp_legacy_0" class="collision" type="capsule" size="0.0095 0.0185151964613" pos="-0.00075 0 0.0185" quat="0.999794789908 0 -0.0202577904244 0" rgba="0.92 0.89 0.84 1" />
              <geom name="index_pp_primitive_0" class="off" type="capsule" size="0.0062028 0.0194016436038" pos="-0.00149555 -3.425e-05 0.01850695" quat="0.000148185573376 -4.71447021923e-07 -0.999994928203 -0.00318144755998" rgba="0.92 0.89 0.84 1" />
              <geom name="index_pp_convex_0" class="off" type="mesh" mesh="index_pp__convex_0" rgba="0.92 0.89 0.84 1" />
              <geom name="index_pp_convex_1" class="off" type="mesh" mesh="index_pp__convex_1" rgba="0.92 0.89 0.84 1" />
              <geom name="index_pp_convex_2" class="off" type="mesh" mesh="index_pp__convex_2" rgba="0.92 0.89 0.84 1" />
              <geom name="index_pp_convex_3" class="off" type="mesh" mesh="index_pp__convex_3" rgba="0.92 0.89 0.84 1" />
              <geom name="index_pp_convex_4" class="off" type="mesh" mesh="index_pp__convex_4" rgba="0.92 0.89 0.84 1" />
              <geom name="index_pp_convex_5" class="off" type="mesh" mesh="index_pp__convex_5" rgba="0.92 0.89 0.84 1" />
              <geom name="index_pp_mesh_2" class="off" type="mesh" mesh="index_pp__pp" rgba="0.92 0.89 0.84 1" />
              <geom name="index_pp_mesh_3" class="off" type="mesh" mesh="index_pp__skin" rgba="0.92 0.89 0.84 1" />
              <site name="index_mcp_site" class="frame" />
              <body name="index_dp" pos="-0.0015 0 0.037">
                <joint name="index_pip" type="hinge" axis="0 1 0" range="-0.311799387799 1.91750229963" />
                <inertial pos="0.000428664954424 0 0.0189116633933" mass="0.0468" fullinertia="9.95699547672e-06 1.00186111258e-05 1.94620902066e-06 0 -2.89153438687e-07 0" />
                <geom name="index_dp_visual_0" class="visual" type="mesh" mesh="index_dp__ip" rgba="0.2 0.21 0.23 1" />
                <geom name="index_dp_visual_1" class="visual" type="mesh" mesh="index_dp__skin" rgba="0.92 0.89 0.84 1" />
                <geom name="index_dp_legacy_0" class="collision" type="capsule" size="0.0095 0.0169" pos="0 0 0.0169" rgba="0.92 0.89 0.84 1" />
                <geom name="index_dp_primitive_0" class="off" type="capsule" size="0.0067104 0.018374777421" pos="-0.00037955 -0.0002869 0.0188433" quat="0.0677814394501 -0.000564614683218 -0.997665421641 -0.00831048367468" rgba="0.92 0.89 0.84 1" />
                <geom name="index_dp_convex_0" class="off" type="mesh" mesh="index_dp__convex_0" rgba="0.92 0.89 0.84 1" />
                <geom name="index_dp_convex_1" class="off" type="mesh" mesh="index_dp__convex_1" rgba="0.92 0.89 0.84 1" />
                <geom name="index_dp_convex_2" class="off" type="mesh" mesh="index_dp__convex_2" rgba="0.92 0.89 0.84 1" />
                <geom name="index_dp_convex_3" class="off" type="mesh" mesh="index_dp__convex_3" rgba="0.92 0.89 0.84 1" />
                <geom name="index_dp_convex_4" class="off" type="mesh" mesh="index_dp__convex_4" rgba="0.92 0.89 0.84 1" />
                <geom name="index_dp_convex_5" class="off" type="mesh" mesh="index_dp__convex_5" rgba="0.92 0.89 0.84 1" />
                <geom name="index_dp_mesh_2" class="off" type="mesh" mesh="index_dp__ip" rgba="0.92 0.89 0.84 1" />
                <geom name="index_dp_mesh_3" class="off" type="mesh" mesh="index_dp__skin" rgba="0.92 0.89 0.84 1" />
                <site name="index_tip" class="frame" pos="0 0 0.0433" />
                <site name="index_pip_site" class="frame" />
              </body>
            </body>
          </body>
          <body name="middle_ap" pos="0.0057 -0.004 0.0785" quat="0.500648660209 0.500648660209 -0.499350497177 0.499350497177">
            <joint name="middle_abd" type="hinge" axis="0 0 1" range="-0.521238898038 0.521238898038" />
            <inertial pos="0.0125582339206 0 -0.000631067031186" mass="0.0049" fullinertia="1.46297972378e-07 4.58588908181e-07 4.76343743367e-07 0 1.66272014447e-08 0" />
            <geom name="middle_ap_visual_0" class="visual" type="mesh" mesh="middle_ap__ap" rgba="0.2 0.21 0.23 1" />
            <geom name="middle_ap_primitive_0" class="off" type="capsule" size="0.0070392 0.00834627236361" pos="0.01211845 0.00012005 -0.00039925" quat="0.687081030462 -8.437995265e-05 0.726580788693 8.9230891013e-05" rgba="0.92 0.89 0.84 1" />
            <geom name="middle_ap_convex_0" class="off" type="mesh" mesh="middle_ap__convex_0" rgba="0.92 0.89 0.84 1" />
            <geom name="middle_ap_convex_1" class="off" type="mesh" mesh="middle_ap__convex_1" rgba="0.92 0.89 0.84 1" />
            <geom name="middle_ap_convex_2" class="off" type="mesh" mesh="middle_ap__convex_2" rgba="0.92 0.89 0.84 1" />
            <geom name="middle_ap_mesh_1" class="off" type="mesh" mesh="middle_ap__ap" rgba="0.92 0.89 0.84 1" />
            <site name="middle_abd_site" class="frame" />
            <body name="middle_pp" pos="0.0199 0 -0.001" quat="0.707106781187 0 0.707106781187 0">
              <joint name="middle_mcp" type="hinge" axis="0 1 0" range="-0.486332312999 1.79532925199" />
              <inertial pos="-0.00110390983409 0 0.0220781966818" mass="0.0127" fullinertia="3.44370044196e-06 3.43250628617e-06 5.3682123006e-07 0 1.45708231173e-07 0" />
              <geom name="middle_pp_visual_0" class="visual" type="mesh" mesh="middle_pp__pp" rgba="0.2 0.21 0.23 1" />
              <geom name="middle_pp_visual_1" class="visual" type="mesh" mesh="middle_pp__skin" rgba="0.92 0.89 0.84 1" />
              <geom name="middle_pp_legacy_0" class="collision" type="capsule" size="0.0095 0.0200249843945" pos="-0.001 0 0.02" quat="0.999688036059 0 -0.0249766002706 0" rgba="0.92 0.89 0.84 1" />
              <geom name="middle_pp_primitive_0" class="off" type="capsule" size="0.0063304 0.0205122423402" pos="-0.00175325 0.0002179 0.0199206" quat="0.999922697066 -0.00259095262688 -0.0121608331959 -3.15105785742e-05" rgba="0.92 0.89 0.84 1" />
              <geom name="middle_pp_convex_0" class="off" type="mesh" mesh="middle_pp__convex_0" rgba="0.92 0.89 0.84 1" />
              <geom name="middle_pp_convex_1" class="off" type="mesh" mesh="middle_pp__convex_1" rgba="0.92 0.89 0.84 1" />
              <geom name="middle_pp_convex_2" class="off" type="mesh" mesh="middle_pp__convex_2" rgba="0.92 0.89 0.84 1" />
              <geom name="middle_pp_convex_3" class="off" type="mesh" mesh="middle_pp__convex_3" rgba="0.92 0.89 0.84 1" />
              <geom name="middle_pp_convex_4" class="off" type="mesh" mesh="middle_pp__convex_4" rgba="0.92 0.89 0.84 1" />
              <geom name="middle_pp_convex_5" class="off" type="mesh" mesh="middle_pp__convex_5" rgba="0.92 0.89 0.84 1" />
              <geom name="middle_pp_mesh_2" class="off" type="mesh" mesh="middle_pp__pp" rgba="0.92 0.89 0.84 1" />
              <geom name="middle_pp_mesh_3" class="off" type="mesh" mesh="middle_pp__skin" rgba="0.92 0.89 0.84 1" />
              <site name="middle_mcp_site" class="frame" />
              <body name="middle_dp" pos="-0.002 0 0.04">
                <joint name="middle_pip" type="hinge" axis="0 1 0" range="-0.311799387799 1.91750229963" />
                <inertial pos="0.000413063522104 0 0.0199564662493" mass="0.0467" fullinertia="1.07496624939e-05 1.08092097038e-05 1.94836709512e-06 0 -2.96460037785e-07 0" />
                <geom name="middle_dp_visual_0" class="visual" type="mesh" mesh="middle_dp__ip" rgba="0.2 0.21 0.23 1" />
                <geom name="middle_dp_visual_1" class="visual" type="mesh" mesh="middle_dp__skin" rgba="0.92 0.89 0.84 1" />
                <geom name="middle_dp_legacy_0" class="collision" type="capsule" size="0.0095 0.0179" pos="0 0 0.0179" rgba="0.92 0.89 0.84 1" />
                <geom name="middle_dp_primitive_0" class="off" type="capsule" size="0.0066662 0.0183058681953" pos="-0.00039845 6.33e-05 0.01924815" quat="0.0670879826932 -0.00017078240811 -0.997743815964 -0.00253990483432" rgba="0.92 0.89 0.84 1" />
                <geom name="middle_dp_convex_0" class="off" type="mesh" mesh="middle_dp__convex_0" rgba="0.92 0.89 0.84 1" />
                <geom name="middle_dp_convex_1" class="off" type="mesh" mesh="middle_dp__convex_1" rgba="0.92 0.89 0.84 1" />
                <geom name="middle_dp_convex_2" class="off" type="mesh" mesh="middle_dp__convex_2" rgba="0.92 0.89 0.84 1" />
                <geom name="middle_dp_convex_3" class="off" type="mesh" mesh="middle_dp__convex_3" rgba="0.92 0.89 0.84 1" />
                <geom name="middle_dp_convex_4" class="off" type="mesh" mesh="middle_dp__convex_4" rgba="0.92 0.89 0.84 1" />
                <geom name="middle_dp_convex_5" class="off" type="mesh" mesh="middle_dp__convex_5" rgba="0.92 0.89 0.84 1" />
                <geom name="middle_dp_mesh_2" class="off" type="mesh" mesh="middle_dp__ip" rgba="0.92 0.89 0.84 1" />
                <geom name="middle_dp_mesh_3" class="off" type="mesh" mesh="middle_dp__skin" rgba="0.92 0.89 0.84 1" />
                <site name="middle_tip" class="frame" pos="0 0 0.0453" />
                <site name="middle_pip_site" class="frame" />
              </body>
            </body>
          </body>
          <body name="ring_ap" pos="-0.0153 -0.0032 0.0713" quat="0.485187985093 0.438495504372 -0.554726682832 0.514385671575">
            <joint name="ring_abd" type="hinge" axis="0 0 1" range="-0.521238898038 0.521238898038" />
            <inertial pos="0.0125582339206 0 -0.000631067031186" mass="0.0049" fullinertia="1.46297972378e-07 4.58588908181e-07 4.76343743367e-07 0 1.66272014447e-08 0" />
            <geom name="ring_ap_visual_0" class="visual" type="mesh" mesh="ring_ap__ap" rgba="0.2 0.21 0.23 1" />
            <geom name="ring_ap_primitive_0" class="off" type="capsule" size="0.0073464 0.00809309307651" pos="0.0123395 -2.535e-05 -0.00056355" quat="0.735744165352 0.00569813432326 -0.677215287795 0.00524484441378" rgba="0.92 0.89 0.84 1" />
            <geom name="ring_ap_convex_0" class="off" type="mesh" mesh="ring_ap__convex_0" rgba="0.92 0.89 0.84 1" />
            <geom name="ring_ap_convex_1" class="off" type="mesh" mesh="ring_ap__convex_1" rgba="0.92 0.89 0.84 1" />
            <geom name="ring_ap_convex_2" class="off" type="mesh" mesh="ring_ap__convex_2" rgba="0.92 0.89 0.84 1" />
            <geom name="ring_ap_mesh_1" class="off" type="mesh" mesh="ring_ap__ap" rgba="0.92 0.89 0.84 1" />
            <site name="ring_abd_site" class="frame" />
            <body name="ring_pp" pos="0.0199 0 -0.001" quat="0.707106781187 0 0.707106781187 0">
              <joint name="ring_mcp" type="hinge" axis="0 1 0" range="-0.486332312999 1.79532925199" />
              <inertial pos="-0.00110390983409 0 0.0220781966818" mass="0.0127" fullinertia="3.44370044196e-06 3.43250628617e-06 5.3682123006e-07 0 1.45708231173e-07 0" />
              <geom name="ring_pp_visual_0" class="visual" type="mesh" mesh="ring_pp__pp" rgba="0.2 0.21 0.23 1" />
              <geom name="ring_pp_visual_1" class="visual" type="mesh" mesh="ring_pp__skin" rgba="0.92 0.89 0.84 1" />
              <geom name="ring_pp_legacy_0" class="collision" type="capsule" size="0.0095 0.0200249843945" pos="-0.001 0 0.02" quat="0.999688036059 0 -0.0249766002706 0" rgba="0.92 0.89 0.84 1" />
              <geom name="ring_pp_primitive_0" class="off" type="capsule" size="0.0063851 0.0206738857135" pos="-0.00171425 0.000262 0.01999675" quat="0.0116937997853 -7.45815392586e-05 0.9999112858 0.00637730457046" rgba="0.92 0.89 0.84 1" />
              <geom name="ring_pp_convex_0" class="off" type="mesh" mesh="ring_pp__convex_0" rgba="0.92 0.89 0.84 1" />
              <geom name="ring_pp_convex_1" class="off" type="mesh" mesh="ring_pp__convex_1" rgba="0.92 0.89 0.84 1" />
              <geom name="ring_pp_convex_2" class="off" type="mesh" mesh="ring_pp__convex_2" rgba="0.92 0.89 0.84 1" />
              <geom name="ring_pp_convex_3" class="off" type="mesh" mesh="ring_pp__convex_3" rgba="0.92 0.89 0.84 1" />
              <geom name="ring_pp_convex_4" class="off" type="mesh" mesh="ring_pp__convex_4" rgba="0.92 0.89 0.84 1" />
              <geom name="ring_pp_convex_5" class="off" type="mesh" mesh="ring_pp__convex_5" rgba="0.92 0.89 0.84 1" />
              <geom name="ring_pp_mesh_2" class="off" type="mesh" mesh="ring_pp__pp" rgba="0.92 0.89 0.84 1" />
              <geom name="ring_pp_mesh_3" class="off" type="mesh" mesh="ring_pp__skin" rgba="0.92 0.89 0.84 1" />
              <site name="ring_mcp_site" class="frame" />
              <body name="ring_dp" pos="-0.002 0 0.04">
                <joint name="ring_pip" type="hinge" axis="0 1 0" range="-0.311799387799 1.91750229963" />
                <inertial pos="0.000413063522104 0 0.0199564662493" mass="0.0467" fullinertia="1.07496624939e-05 1.08092097038e-05 1.94836709512e-06 0 -2.96460037785e-07 0" />
                <geom name="ring_dp_visual_0" class="visual" type="mesh" mesh="ring_dp__ip" rgba="0.2 0.21 0.23 1" />
                <geom name="ring_dp_visual_1" class="visual" type="mesh" mesh="ring_dp__skin" rgba="0.92 0.89 0.84 1" />
                <geom name="ring_dp_legacy_0" class="collision" type="capsule" size="0.0095 0.0179" pos="0 0 0.0179" rgba="0.92 0.89 0.84 1" />
                <geom name="ring_dp_primitive_0" class="off" type="capsule" size="0.0066694 0.0189001403763" pos="-0.00061435 3.64e-05 0.01883295" quat="0.0713923221984 -0.000131451999083 -0.997446613155 -0.00183656095278" rgba="0.92 0.89 0.84 1" />
                <geom name="ring_dp_convex_0" class="off" type="mesh" mesh="ring_dp__convex_0" rgba="0.92 0.89 0.84 1" />
                <geom name="ring_dp_convex_1" class="off" type="mesh" mesh="ring_dp__convex_1" rgba="0.92 0.89 0.84 1" />
                <geom name="ring_dp_convex_2" class="off" type="mesh" mesh="ring_dp__convex_2" rgba="0.92 0.89 0.84 1" />
                <geom name="ring_dp_convex_3" class="off" type="mesh" mesh="ring_dp__convex_3" rgba="0.92 0.89 0.84 1" />
                <geom name="ring_dp_convex_4" class="off" type="mesh" mesh="ring_dp__convex_4" rgba="0.92 0.89 0.84 1" />
                <geom name="ring_dp_convex_5" class="off" type="mesh" mesh="ring_dp__convex_5" rgba="0.92 0.89 0.84 1" />
                <geom name="ring_dp_mesh_2" class="off" type="mesh" mesh="ring_dp__ip" rgba="0.92 0.89 0.84 1" />
                <geom name="ring_dp_mesh_3" class="off" type="mesh" mesh="ring_dp__skin" rgba="0.92 0.89 0.84 1" />
                <site name="ring_tip" class="frame" pos="0 0 0.0453" />
                <site name="ring_pip_site" class="frame" />
              </body>
            </body>
          </body>
          <body name="pinky_ap" pos="-0.0356 0.0007 0.0621" quat="0.457329930338 0.340207985266 -0.613868436059 0.546144124557">
            <joint name="pinky_abd" type="hinge" axis="0 0 1" range="-0.573598775598 0.573598775598" />
            <inertial pos="0.0118506792687 0 -0.000665768498243" mass="0.0041" fullinertia="1.08490789147e-07 3.04557825531e-07 3.23550538334e-07 0 1.21202619539e-08 0" />
            <geom name="pinky_ap_visual_0" class="visual" type="mesh" mesh="pinky_ap__ap" rgba="0.2 0.21 0.23 1" />
            <geom name="pinky_ap_primitive_0" class="off" type="capsule" size="0.0064133 0.00760481972518" pos="0.0107908 -0.00017075 -0.0004574" quat="0.683860522121 -0.000159616208767 0.729612727278 0.000170294985058" rgba="0.92 0.89 0.84 1" />
            <geom name="pinky_ap_convex_0" class="off" type="mesh" mesh="pinky_ap__convex_0" rgba="0.92 0.89 0.84 1" />
            <geom name="pinky_ap_convex_1" class="off" type="mesh" mesh="pinky_ap__convex_1" rgba="0.92 0.89 0.84 1" />
            <geom name="pinky_ap_convex_2" class="off" type="mesh" mesh="pinky_ap__convex_2" rgba="0.92 0.89 0.84 1" />
            <geom name="pinky_ap_mesh_1" class="off" type="mesh" mesh="pinky_ap__ap" rgba="0.92 0.89 0.84 1" />
            <site name="pinky_abd_site" class="frame" />
            <body name="pinky_pp" pos="0.0178 0 -0.001" quat="0.707106781187 0 0.707106781187 0">
              <joint name="pinky_mcp" type="hinge" axis="0 1 0" range="-0.486332312999 1.79532925199" />
              <inertial pos="-0.000576381628247 0 0.0178678304757" mass="0.0081" fullinertia="1.4590732878e-06 1.44298024274e-06 2.7401776646e-07 0 3.82674178767e-08 0" />
              <geom name="pinky_pp_visual_0" class="visual" type="mesh" mesh="pinky_pp__pp" rgba="0.2 0.21 0.23 1" />
              <geom name="pinky_pp_visual_1" class="visual" type="mesh" mesh="pinky_pp__skin" rgba="0.92 0.89 0.84 1" />
              <geom name="pinky_pp_legacy_0" class="collision" type="capsule" size="0.0085 0.0155080624193" pos="-0.0005 0 0.0155" quat="0.999870020138 0 -0.0161227426373 0" rgba="0.92 0.89 0.84 1" />
              <geom name="pinky_pp_primitive_0" class="off" type="capsule" size="0.0054863 0.0168358778056" pos="-0.00145805 5.55e-05 0.01693315" quat="0.999998102181 0.00172251374967 0.000910262876197 -1.56794329574e-06" rgba="0.92 0.89 0.84 1" />
              <geom name="pinky_pp_convex_0" class="off" type="mesh" mesh="pinky_pp__convex_0" rgba="0.92 0.89 0.84 1" />
              <geom name="pinky_pp_convex_1" class="off" type="mesh" mesh="pinky_pp__convex_1" rgba="0.92 0.89 0.84 1" />
              <geom name="pinky_pp_convex_2" class="off" type="mesh" mesh="pinky_pp__convex_2" rgba="0.92 0.89 0.84 1" />
              <geom name="pinky_pp_convex_3" class="off" type="mesh" mesh="pinky_pp__convex_3" rgba="0.92 0.89 0.84 1" />
              <geom name="pinky_pp_convex_4" class="off" type="mesh" mesh="pinky_pp__convex_4" rgba="0.92 0.89 0.84 1" />
              <geom name="pinky_pp_convex_5" class="off" type="mesh" mesh="pinky_pp__convex_5" rgba="0.92 0.89 0.84 1" />
              <geom name="pinky_pp_mesh_2" class="off" type="mesh" mesh="pinky_pp__pp" rgba="0.92 0.89 0.84 1" />
              <geom name="pinky_pp_mesh_3" class="off" type="mesh" mesh="pinky_pp__skin" rgba="0.92 0.89 0.84 1" />
              <site name="pinky_mcp_site" class="frame" />
              <body name="pinky_dp" pos="-0.001 0 0.031">
                <joint name="pinky_pip" type="hinge" axis="0 1 0" range="-0.311799387799 1.91750229963" />
                <inertial pos="0.000432702687347 0 0.0166895346855" mass="0.0332" fullinertia="5.54315897677e-06 5.5872229394e-06 1.11313597429e-06 0 -1.82235959737e-07 0" />
                <geom name="pinky_dp_visual_0" class="visual" type="mesh" mesh="pinky_dp__ip" rgba="0.2 0.21 0.23 1" />
                <geom name="pinky_dp_visual_1" class="visual" type="mesh" mesh="pinky_dp__skin" rgba="0.92 0.89 0.84 1" />
                <geom name="pinky_dp_legacy_0" class="collision" type="capsule" size="0.0085 0.0149" pos="0 0 0.0149" rgba="0.92 0.89 0.84 1" />
                <geom name="pinky_dp_primitive_0" class="off" type="capsule" size="0.0061603 0.0151025737622" pos="0.00032005 7.35e-05 0.0160246" quat="0.0977417018987 -0.000188008149501 -0.995209957644 -0.00191430657403" rgba="0.92 0.89 0.84 1" />
                <geom name="pinky_dp_convex_0" class="off" type="mesh" mesh="pinky_dp__convex_0" rgba="0.92 0.89 0.84 1" />
                <geom name="pinky_dp_convex_1" class="off" type="mesh" mesh="pinky_dp__convex_1" rgba="0.92 0.89 0.84 1" />
                <geom name="pinky_dp_convex_2" class="off" type="mesh" mesh="pinky_dp__convex_2" rgba="0.92 0.89 0.84 1" />
                <geom name="pinky_dp_convex_3" class="off" type="mesh" mesh="pinky_dp__convex_3" rgba="0.92 0.89 0.84 1" />
                <geom name="pinky_dp_convex_4" class="off" type="mesh" mesh="pinky_dp__convex_4" rgba="0.92 0.89 0.84 1" />
                <geom name="pinky_dp_convex_5" class="off" type="mesh" mesh="pinky_dp__convex_5" rgba="0.92 0.89 0.84 1" />
                <geom name="pinky_dp_mesh_2" class="off" type="mesh" mesh="pinky_dp__ip" rgba="0.92 0.89 0.84 1" />
                <geom name="pinky_dp_mesh_3" class="off" type="mesh" mesh="pinky_dp__skin" rgba="0.92 0.89 0.84 1" />
                <site name="pinky_tip" class="frame" pos="0 0 0.0383" />
                <site name="pinky_pip_site" class="frame" />
              </body>
            </body>
          </body>
        </body>
      </body>
      <camera name="wrist" fovy="70" pos="0.007 0.025 -0.11" quat="0 0 0.91121564267 -0.411929669427" />
    </body>
    <body name="cube" pos="0 0 0.192" quat="0 1 0 0">
      <freejoint name="cube" />
      <geom name="cube" type="box" contype="2" conaffinity="15" condim="3" group="0" priority="1" size="0.018 0.018 0.018" friction="1.2 0.005 0.0001" mass="0.08" rgba="0.55 0.55 0.58 1" />
      <geom name="cube_red" type="box" contype="0" conaffinity="0" group="2" size="0.01548 0.01548 0.0012" density="0" pos="0 0 0.017" rgba="0.85 0.12 0.1 1" />
      <geom name="cube_white" type="box" contype="0" conaffinity="0" group="2" size="0.01548 0.01548 0.0012" density="0" pos="0 0 -0.017" rgba="0.95 0.95 0.95 1" />
      <geom name="cube_blue" type="box" contype="0" conaffinity="0" group="2" size="0.0012 0.01548 0.01548" density="0" pos="0.017 0 0" rgba="0.15 0.35 0.85 1" />
      <geom name="cube_green" type="box" contype="0" conaffinity="0" group="2" size="0.0012 0.01548 0.01548" density="0" pos="-0.017 0 0" rgba="0.15 0.65 0.25 1" />
      <geom name="cube_yellow" type="box" contype="0" conaffinity="0" group="2" size="0.01548 0.0012 0.01548" density="0" pos="0 0.017 0" rgba="0.95 0.8 0.15 1" />
      <geom name="cube_orange" type="box" contype="0" conaffinity="0" group="2" size="0.01548 0.0012 0.01548" density="0" pos="0 -0.017 0" rgba="0.95 0.5 0.1 1" />
      <site name="cube_centre" group="4" size="0.003" />
      <site name="red_face" group="4" pos="0 0 0.018" size="0.003" />
    </body>
  </worldbody>
  <contact>
    <exclude name="exclude_forearm_carpals" body1="forearm" body2="carpals" />
    <exclude name="exclude_carpals_thumb_ap" body1="carpals" body2="thumb_ap" />
    <exclude name="exclude_carpals_index_pp" body1="carpals" body2="index_pp" />
    <exclude name="exclude_carpals_middle_pp" body1="carpals" body2="middle_pp" />
    <exclude name="exclude_carpals_ring_pp" body1="carpals" body2="ring_pp" />
    <exclude name="exclude_carpals_pinky_pp" body1="carpals" body2="pinky_pp" />
  </contact>
  <actuator>
    <position name="wrist" ctrlrange="-1.1344640138 0.610865238198" joint="wrist" />
    <position name="thumb_cmc" ctrlrange="-0.785398163397 0.575958653158" joint="thumb_cmc" />
    <position name="thumb_abd" ctrlrange="-0.314159265359 0.959931088597" joint="thumb_abd" />
    <position name="thumb_mcp" ctrlrange="-0.436332312999 1.74532925199" joint="thumb_mcp" />
    <position name="thumb_dip" ctrlrange="-0.261799387799 1.86750229963" joint="thumb_dip" />
    <position name="index_abd" ctrlrange="-0.436332312999 0.523598775598" joint="index_abd" />
    <position name="index_mcp" ctrlrange="-0.436332312999 1.74532925199" joint="index_mcp" />
    <position name="index_pip" ctrlrange="-0.261799387799 1.86750229963" joint="index_pip" />
    <position name="middle_abd" ctrlrange="-0.471238898038 0.471238898038" joint="middle_abd" />
    <position name="middle_mcp" ctrlrange="-0.436332312999 1.74532925199" joint="middle_mcp" />
    <position name="middle_pip" ctrlrange="-0.261799387799 1.86750229963" joint="middle_pip" />
    <position name="ring_abd" ctrlrange="-0.471238898038 0.471238898038" joint="ring_abd" />
    <position name="ring_mcp" ctrlrange="-0.436332312999 1.74532925199" joint="ring_mcp" />
    <position name="ring_pip" ctrlrange="-0.261799387799 1.86750229963" joint="ring_pip" />
    <position name="pinky_abd" ctrlrange="-0.523598775598 0.523598775598" joint="pinky_abd" />
    <position name="pinky_mcp" ctrlrange="-0.436332312999 1.74532925199" joint="pinky_mcp" />
    <position name="pinky_pip" ctrlrange="-0.261799387799 1.86750229963" joint="pinky_pip" />
  </actuator>
</mujoco>
