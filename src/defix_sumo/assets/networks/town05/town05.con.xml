<?xml version="1.0" encoding="UTF-8"?>
<!-- Unmarked mid-block crossings (vehicles keep priority); junction crosswalks are guessed. -->
<connections>
    <crossing node="mid_r1_a" edges="c0r1_mid_r1_a mid_r1_a_c0r1" priority="false"/>
    <crossing node="mid_r2_b" edges="c2r2_mid_r2_b mid_r2_b_c2r2" priority="false"/>
    <crossing node="mid_r3_d" edges="c4r3_mid_r3_d mid_r3_d_c4r3" priority="false"/>
    <crossing node="mid_c0_e" edges="c0r3_mid_c0_e mid_c0_e_c0r3" priority="false"/>
    <crossing node="mid_c3_c" edges="c3r3_mid_c3_c mid_c3_c_c3r3" priority="false"/>
</connections>
