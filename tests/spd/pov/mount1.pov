// POV-Ray 3 scene file
background { color red 0.078 green 0.361 blue 0.753 }

camera {
    location <-1.6, 1.6, 1.7>
    direction <0.565332, -0.565332, -0.600665>
    right     <-0.585786, -0.585786, 0>
    up        <0.351862, -0.351862, 0.662328>
} // camera

light_source {
    <-100, -100, 100> color red 1 green 1 blue 1
} // light

#declare txt001 = texture {
    pigment {
        color red 1 green 1 blue 1 filter 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.1
        phong 0.4  phong_size 101.148
        reflection 0.1
        refraction 1.0 ior 1.5
    } // finish
} // texture txt001

sphere { <-0.8, 0.8, 1.20821>, 0.17  texture { txt001 } }

sphere { <-0.661196, 0.661196, 0.930598>, 0.17  texture { txt001 } }

sphere { <-0.749194, 0.98961, 0.930598>, 0.17  texture { txt001 } }

sphere { <-0.98961, 0.749194, 0.930598>, 0.17  texture { txt001 } }

#declare txt002 = texture {
    pigment {
        color red 0.5 green 0.45 blue 0.35
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 1
    } // finish
} // texture txt002

object {
    triangle {
        <-1, -1, 0>,
        <0, -1, -0.5481>,
        <0, 0, 0.529551>
    } // tri
    texture { txt002 }
} // object

object {
    triangle {
        <0, 0, 0.529551>,
        <-1, 0, -0.314742>,
        <-1, -1, 0>
    } // tri
    texture { txt002 }
} // object

object {
    triangle {
        <0, -1, -0.5481>,
        <1, -1, 0>,
        <1, 0, 0.657244>
    } // tri
    texture { txt002 }
} // object

object {
    triangle {
        <1, 0, 0.657244>,
        <0, 0, 0.529551>,
        <0, -1, -0.5481>
    } // tri
    texture { txt002 }
} // object

object {
    triangle {
        <0, 0, 0.529551>,
        <1, 0, 0.657244>,
        <1, 1, 0>
    } // tri
    texture { txt002 }
} // object

object {
    triangle {
        <1, 1, 0>,
        <0, 1, -0.00294902>,
        <0, 0, 0.529551>
    } // tri
    texture { txt002 }
} // object

object {
    triangle {
        <-1, 0, -0.314742>,
        <0, 0, 0.529551>,
        <0, 1, -0.00294902>
    } // tri
    texture { txt002 }
} // object

object {
    triangle {
        <0, 1, -0.00294902>,
        <-1, 1, 0>,
        <-1, 0, -0.314742>
    } // tri
    texture { txt002 }
} // object

