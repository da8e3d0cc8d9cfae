// POV-Ray 3 scene file
background { color red 0.078 green 0.361 blue 0.753 }

camera {
    location <4.86, 7.2, 5.4>
    direction <-0.475149, -0.703924, -0.527943>
    right     <-0.686641, 0.463482, -0>
    up        <-0.244692, -0.362507, 0.703566>
} // camera

light_source {
    <-3.1, 9.8, 12.1> color red 0.707107 green 0.707107 blue 0.707107
} // light

light_source {
    <11.3, 5.1, 8.8> color red 0.707107 green 0.707107 blue 0.707107
} // light

#declare txt001 = texture {
    pigment {
        color red 1 green 1 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.5  phong_size 4.81884
        reflection 0.5
    } // finish
} // texture txt001

#declare txt002 = texture {
    pigment {
        color red 0.5 green 0.5 blue 0.5
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.5  phong_size 4.81884
        reflection 0.5
    } // finish
} // texture txt002

object {
    triangle {
        <-4, -4, 0>,
        <4, -4, 0>,
        <-4, 4, 0>
    } // tri
    texture { txt002 }
} // object

object {
    triangle {
        <4, -4, 0>,
        <4, 4, 0>,
        <-4, 4, 0>
    } // tri
    texture { txt002 }
} // object

#declare txt003 = texture {
    pigment {
        color red 1 green 0.5 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.75
        phong 0.25  phong_size 3.0827
        reflection 0.25
    } // finish
} // texture txt003

object {
    smooth_triangle {
        <1.4, 0, 2.4> <-0.902861, -0, -0.429934>,
        <0, -1.4, 2.4> <7.30595e-17, 0.902861, -0.429934>,
        <0, -1.5, 2.4> <-6.81889e-17, -0.902861, 0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, -1.5, 2.4> <-6.81889e-17, -0.902861, 0.429934>,
        <1.5, 0, 2.4> <0.902861, 0, 0.429934>,
        <1.4, 0, 2.4> <-0.902861, -0, -0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, -1.4, 2.4> <0, 0.902861, -0.429934>,
        <-1.4, 0, 2.4> <0.902861, -7.30595e-17, -0.429934>,
        <-1.5, 0, 2.4> <-0.902861, 6.81889e-17, 0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-1.5, 0, 2.4> <-0.902861, 6.81889e-17, 0.429934>,
        <0, -1.5, 2.4> <0, -0.902861, 0.429934>,
        <0, -1.4, 2.4> <0, 0.902861, -0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-1.4, 0, 2.4> <0.902861, 0, -0.429934>,
        <0, 1.4, 2.4> <-7.30595e-17, -0.902861, -0.429934>,
        <0, 1.5, 2.4> <6.81889e-17, 0.902861, 0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, 1.5, 2.4> <6.81889e-17, 0.902861, 0.429934>,
        <-1.5, 0, 2.4> <-0.902861, 0, 0.429934>,
        <-1.4, 0, 2.4> <0.902861, 0, -0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, 1.4, 2.4> <0, -0.902861, -0.429934>,
        <1.4, 0, 2.4> <-0.902861, 7.30595e-17, -0.429934>,
        <1.5, 0, 2.4> <0.902861, -6.81889e-17, 0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <1.5, 0, 2.4> <0.902861, -6.81889e-17, 0.429934>,
        <0, 1.5, 2.4> <-0, 0.902861, 0.429934>,
        <0, 1.4, 2.4> <0, -0.902861, -0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <1.5, 0, 2.4> <0.902861, 0, 0.429934>,
        <0, -1.5, 2.4> <-2.27296e-16, -0.902861, 0.429934>,
        <0, -2, 0.9> <0, -1, -0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, -2, 0.9> <0, -1, -0>,
        <2, 0, 0.9> <1, 0, 0>,
        <1.5, 0, 2.4> <0.902861, 0, 0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, -1.5, 2.4> <0, -0.902861, 0.429934>,
        <-1.5, 0, 2.4> <-0.902861, 2.27296e-16, 0.429934>,
        <-2, 0, 0.9> <-1, 0, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-2, 0, 0.9> <-1, 0, 0>,
        <0, -2, 0.9> <-0, -1, -0>,
        <0, -1.5, 2.4> <0, -0.902861, 0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-1.5, 0, 2.4> <-0.902861, 0, 0.429934>,
        <0, 1.5, 2.4> <2.27296e-16, 0.902861, 0.429934>,
        <0, 2, 0.9> <0, 1, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, 2, 0.9> <0, 1, 0>,
        <-2, 0, 0.9> <-1, 0, 0>,
        <-1.5, 0, 2.4> <-0.902861, 0, 0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, 1.5, 2.4> <-0, 0.902861, 0.429934>,
        <1.5, 0, 2.4> <0.902861, -2.27296e-16, 0.429934>,
        <2, 0, 0.9> <1, 0, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <2, 0, 0.9> <1, 0, 0>,
        <0, 2, 0.9> <-0, 1, 0>,
        <0, 1.5, 2.4> <-0, 0.902861, 0.429934>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <2, 0, 0.9> <1, 0, 0>,
        <0, -2, 0.9> <-0, -1, -0>,
        <0, -1.5, 0.15> <-0, -1, -0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, -1.5, 0.15> <-0, -1, -0>,
        <1.5, 0, 0.15> <1, 0, 0>,
        <2, 0, 0.9> <1, 0, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, -2, 0.9> <-0, -1, -0>,
        <-2, 0, 0.9> <-1, 0, 0>,
        <-1.5, 0, 0.15> <-1, 0, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-1.5, 0, 0.15> <-1, 0, 0>,
        <0, -1.5, 0.15> <-0, -1, -0>,
        <0, -2, 0.9> <-0, -1, -0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-2, 0, 0.9> <-1, 0, 0>,
        <0, 2, 0.9> <-0, 1, 0>,
        <0, 1.5, 0.15> <-0, 1, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, 1.5, 0.15> <-0, 1, 0>,
        <-1.5, 0, 0.15> <-1, 0, 0>,
        <-2, 0, 0.9> <-1, 0, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, 2, 0.9> <-0, 1, 0>,
        <2, 0, 0.9> <1, 0, 0>,
        <1.5, 0, 0.15> <1, 0, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <1.5, 0, 0.15> <1, 0, 0>,
        <0, 1.5, 0.15> <-0, 1, 0>,
        <0, 2, 0.9> <-0, 1, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-1.6, 0, 2.025> <-0, -0, -1>,
        <-1.5, 0, 2.25> <0, 1.97373e-15, 1>,
        <-3, 0, 1.8> <-1, -4.93432e-16, -0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-3, 0, 1.8> <-1, -4.93432e-16, -0>,
        <-2.7, 0, 1.8> <1, 0, 2.63164e-15>,
        <-1.6, 0, 2.025> <-0, -0, -1>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-1.5, 0, 2.25> <0, -0, 1>,
        <-1.6, 0, 2.025> <-0, -4.93432e-16, -1>,
        <-2.7, 0, 1.8> <1, 4.93432e-16, 2.63164e-15>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-2.7, 0, 1.8> <1, 4.93432e-16, 2.63164e-15>,
        <-3, 0, 1.8> <-1, 0, 0>,
        <-1.5, 0, 2.25> <0, -0, 1>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-2.7, 0, 1.8> <1, 0, 0>,
        <-3, 0, 1.8> <-1, -9.86865e-16, -0>,
        <-1.9, 0, 0.6> <-0.410365, 4.49972e-17, -0.911922>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-1.9, 0, 0.6> <-0.410365, 4.49972e-17, -0.911922>,
        <-2, 0, 0.9> <0.410365, 0, 0.911922>,
        <-2.7, 0, 1.8> <1, 0, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-3, 0, 1.8> <-1, 0, 0>,
        <-2.7, 0, 1.8> <1, 9.86865e-16, 0>,
        <-2, 0, 0.9> <0.410365, 1.30492e-15, 0.911922>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-2, 0, 0.9> <0.410365, 1.30492e-15, 0.911922>,
        <-1.9, 0, 0.6> <-0.410365, 0, -0.911922>,
        <-3, 0, 1.8> <-1, 0, 0>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <1.7, 0, 1.425> <-0, 0, 1>,
        <1.7, 0, 0.6> <0.158678, 9.39168e-16, -0.98733>,
        <3.3, 0, 2.4> <0.384615, 6.46776e-15, -0.923077>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <3.3, 0, 2.4> <0.384615, 6.46776e-15, -0.923077>,
        <2.7, 0, 2.4> <-0.6, 0, 0.8>,
        <1.7, 0, 1.425> <-0, 0, 1>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <1.7, 0, 0.6> <0.158678, 0, -0.98733>,
        <1.7, 0, 1.425> <0, -4.48575e-16, 1>,
        <2.7, 0, 2.4> <-0.6, -3.55271e-15, 0.8>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <2.7, 0, 2.4> <-0.6, -3.55271e-15, 0.8>,
        <3.3, 0, 2.4> <0.384615, 0, -0.923077>,
        <1.7, 0, 0.6> <0.158678, 0, -0.98733>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <2.7, 0, 2.4> <-0.6, 0, 0.8>,
        <3.3, 0, 2.4> <0.384615, -2.55067e-15, -0.923077>,
        <3.2, 0, 2.4> <-0.410365, 4.31973e-15, 0.911922>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <3.2, 0, 2.4> <-0.410365, 4.31973e-15, 0.911922>,
        <2.8, 0, 2.4> <0.6, 0, -0.8>,
        <2.7, 0, 2.4> <-0.6, 0, 0.8>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <3.3, 0, 2.4> <0.384615, 0, -0.923077>,
        <2.7, 0, 2.4> <-0.6, 2.24387e-29, 0.8>,
        <2.8, 0, 2.4> <0.6, -3.73979e-29, -0.8>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <2.8, 0, 2.4> <0.6, -3.73979e-29, -0.8>,
        <3.2, 0, 2.4> <-0.410365, 0, 0.911922>,
        <3.3, 0, 2.4> <0.384615, 0, -0.923077>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, -0.2, 2.7> <-3.17207e-15, -0.6, 0.8>,
        <0.2, 0, 2.7> <0.6, 0, 0.8>,
        <0, 0, 3.15> <0, 0, 1>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-0.2, 0, 2.7> <-0.6, 3.17207e-15, 0.8>,
        <0, -0.2, 2.7> <0, -0.6, 0.8>,
        <0, 0, 3.15> <0, 0, 1>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, 0.2, 2.7> <3.17207e-15, 0.6, 0.8>,
        <-0.2, 0, 2.7> <-0.6, 0, 0.8>,
        <0, 0, 3.15> <0, 0, 1>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0.2, 0, 2.7> <0.6, -3.17207e-15, 0.8>,
        <0, 0.2, 2.7> <-0, 0.6, 0.8>,
        <0, 0, 3.15> <0, 0, 1>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0.2, 0, 2.7> <0.6, 0, 0.8>,
        <0, -0.2, 2.7> <-9.91271e-17, -0.6, 0.8>,
        <6.66134e-16, -1.3, 2.4> <-4.06675e-16, -1, -1.4803e-15>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <6.66134e-16, -1.3, 2.4> <-4.06675e-16, -1, -1.4803e-15>,
        <1.3, 0, 2.4> <1, 0, -9.86865e-16>,
        <0.2, 0, 2.7> <0.6, 0, 0.8>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, -0.2, 2.7> <0, -0.6, 0.8>,
        <-0.2, 0, 2.7> <-0.6, 9.91271e-17, 0.8>,
        <-1.3, -6.66134e-16, 2.4> <-1, 4.06675e-16, -1.4803e-15>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-1.3, -6.66134e-16, 2.4> <-1, 4.06675e-16, -1.4803e-15>,
        <0, -1.3, 2.4> <-0, -1, -9.86865e-16>,
        <0, -0.2, 2.7> <0, -0.6, 0.8>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-0.2, 0, 2.7> <-0.6, 0, 0.8>,
        <0, 0.2, 2.7> <9.91271e-17, 0.6, 0.8>,
        <-6.66134e-16, 1.3, 2.4> <4.06675e-16, 1, -1.4803e-15>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-6.66134e-16, 1.3, 2.4> <4.06675e-16, 1, -1.4803e-15>,
        <-1.3, 0, 2.4> <-1, 0, -9.86865e-16>,
        <-0.2, 0, 2.7> <-0.6, 0, 0.8>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, 0.2, 2.7> <-0, 0.6, 0.8>,
        <0.2, 0, 2.7> <0.6, -9.91271e-17, 0.8>,
        <1.3, 6.66134e-16, 2.4> <1, -4.06675e-16, -1.4803e-15>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <1.3, 6.66134e-16, 2.4> <1, -4.06675e-16, -1.4803e-15>,
        <0, 1.3, 2.4> <0, 1, -9.86865e-16>,
        <0, 0.2, 2.7> <-0, 0.6, 0.8>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, 1.5, 0.15> <0, 1, -0>,
        <1.5, 0, 0.15> <1, 0, 0>,
        <0, 0, 0> <0, 0, -1>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <-1.5, 0, 0.15> <-1, 0, 0>,
        <0, 1.5, 0.15> <0, 1, -0>,
        <0, 0, 0> <0, 0, -1>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <0, -1.5, 0.15> <0, -1, 0>,
        <-1.5, 0, 0.15> <-1, 0, 0>,
        <0, 0, 0> <0, 0, -1>
    } // tri
    texture { txt003 }
} // object

object {
    smooth_triangle {
        <1.5, 0, 0.15> <1, 0, 0>,
        <0, -1.5, 0.15> <0, -1, 0>,
        <0, 0, 0> <0, 0, -1>
    } // tri
    texture { txt003 }
} // object

