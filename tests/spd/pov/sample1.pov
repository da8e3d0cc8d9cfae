// POV-Ray 3 scene file
background { color red 0.8 green 0.8 blue 0.8 }

camera {
    location <0, 5, -5>
    direction <0, -0.707107, 0.707107>
    right     <-0.828427, -0, 0>
    up        <0, 0.585786, 0.585786>
} // camera

light_source {
    <-10, 20, -20> color red 1 green 1 blue 1
} // light

#declare txt001 = texture {
    pigment {
        color red 0 green 1 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.7
        phong 0.7  phong_size 45.2776
    } // finish
} // texture txt001

torus {
    2, 0.5
    rotate <-19.4712, 0, -45>
    translate <-1, 0, 0>
    texture { txt001 }
} // torus

#declare txt002 = texture {
    pigment {
        color red 1 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.7
        phong 0.7  phong_size 45.2776
    } // finish
} // texture txt002

torus {
    2, 0.5
    rotate <-26.5651, 0, -0>
    texture { txt002 }
} // torus

#declare txt003 = texture {
    pigment {
        color red 1 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.7
        phong 0.7  phong_size 45.2776
    } // finish
} // texture txt003

torus {
    2, 0.5
    rotate <-19.4712, 0, 45>
    translate <1, 0, 0>
    texture { txt003 }
} // torus

#declare txt004 = texture {
    pigment {
        color red 1 green 0 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.7
        phong 0.7  phong_size 45.2776
    } // finish
} // texture txt004

cone {
    <0, 2, 0>, 0.1,
    <0, -2, 0>, 2 open
    texture { txt004 }
}

#declare txt005 = texture {
    pigment {
        color red 1 green 0 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.7
        phong 0.7  phong_size 45.2776
    } // finish
} // texture txt005

disc { <0, -2, 0> <0, 1, 0> 4 texture { txt005 } }

