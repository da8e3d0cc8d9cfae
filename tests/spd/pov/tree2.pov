// POV-Ray 3 scene file
background { color red 0.078 green 0.361 blue 0.753 }

camera {
    location <4.5, 0.4, 2>
    direction <-0.990028, -0.0880025, -0.110003>
    right     <-0.0733488, 0.825174, -0>
    up        <-0.0907716, -0.00806859, 0.8234>
} // camera

light_source {
    <-5, 5, 50> color red 0.377964 green 0.377964 blue 0.377964
} // light

light_source {
    <30, -30, 30> color red 0.377964 green 0.377964 blue 0.377964
} // light

light_source {
    <-40, -30, 20> color red 0.377964 green 0.377964 blue 0.377964
} // light

light_source {
    <10, 30, 40> color red 0.377964 green 0.377964 blue 0.377964
} // light

light_source {
    <-30, 40, 10> color red 0.377964 green 0.377964 blue 0.377964
} // light

light_source {
    <50, 25, 20> color red 0.377964 green 0.377964 blue 0.377964
} // light

light_source {
    <-10, -60, 30> color red 0.377964 green 0.377964 blue 0.377964
} // light

#declare txt001 = texture {
    pigment {
        color red 0.2 green 0.7 blue 0.2
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 1
    } // finish
} // texture txt001

object {
    triangle {
        <50, 50, 0>,
        <-50, -50, 0>,
        <50, -50, 0>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <50, 50, 0>,
        <-50, 50, 0>,
        <-50, -50, 0>
    } // tri
    texture { txt001 }
} // object

#declare txt002 = texture {
    pigment {
        color red 0.55 green 0.4 blue 0.2
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 1
    } // finish
} // texture txt002

cone {
    <0, 0, 1>, 0.1005,
    <0, 0, 0>, 0.15 open
    texture { txt002 }
}

sphere { <0, 0, 1>, 0.1005  texture { txt002 } }

cone {
    <0.417812, -2.55836e-17, 1.49793>, 0.067335,
    <0, 0, 1>, 0.1005 open
    texture { txt002 }
}

sphere { <0.417812, -2.55836e-17, 1.49793>, 0.067335  texture { txt002 } }

cone {
    <0.625853, 0.271578, 1.74586>, 0.0451145,
    <0.417812, -2.55836e-17, 1.49793>, 0.067335 open
    texture { txt002 }
}

sphere { <0.625853, 0.271578, 1.74586>, 0.0451145  texture { txt002 } }

cone {
    <0.588193, -0.147304, 1.89327>, 0.0451145,
    <0.417812, -2.55836e-17, 1.49793>, 0.067335 open
    texture { txt002 }
}

sphere { <0.588193, -0.147304, 1.89327>, 0.0451145  texture { txt002 } }

cone {
    <-0.226621, 0.190158, 1.63442>, 0.067335,
    <0, 0, 1>, 0.1005 open
    texture { txt002 }
}

sphere { <-0.226621, 0.190158, 1.63442>, 0.067335  texture { txt002 } }

cone {
    <-0.527457, 0.0607989, 1.95031>, 0.0451145,
    <-0.226621, 0.190158, 1.63442>, 0.067335 open
    texture { txt002 }
}

sphere { <-0.527457, 0.0607989, 1.95031>, 0.0451145  texture { txt002 } }

cone {
    <-0.17601, 0.354773, 2.09315>, 0.0451145,
    <-0.226621, 0.190158, 1.63442>, 0.067335 open
    texture { txt002 }
}

sphere { <-0.17601, 0.354773, 2.09315>, 0.0451145  texture { txt002 } }

