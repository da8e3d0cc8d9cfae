// POV-Ray 3 scene file
background { color red 0.078 green 0.361 blue 0.753 }

camera {
    location <1.02285, -3.17715, -2.17451>
    direction <-0.250252, 0.773225, 0.582663>
    right     <0.648897, -0.159084, 0.489813>
    up        <-0.471428, -0.500665, 0.461932>
} // camera

light_source {
    <2, -18, -5> color red 1 green 1 blue 1
} // light

#declare txt001 = texture {
    pigment {
        color red 1 green 0.2 blue 0.2
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 1
    } // finish
} // texture txt001

object {
    triangle {
        <-1, -1, 1>,
        <-1, 0, 0>,
        <0, -1, 0>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <0, 0, 1>,
        <0, -1, 0>,
        <-1, 0, 0>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <0, -1, 0>,
        <0, 0, 1>,
        <-1, -1, 1>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <-1, 0, 0>,
        <-1, -1, 1>,
        <0, 0, 1>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <-1, 0, 0>,
        <-1, 1, -1>,
        <0, 0, -1>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <0, 1, 0>,
        <0, 0, -1>,
        <-1, 1, -1>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <0, 0, -1>,
        <0, 1, 0>,
        <-1, 0, 0>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <-1, 1, -1>,
        <-1, 0, 0>,
        <0, 1, 0>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <0, -1, 0>,
        <0, 0, -1>,
        <1, -1, -1>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <1, 0, 0>,
        <1, -1, -1>,
        <0, 0, -1>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <1, -1, -1>,
        <1, 0, 0>,
        <0, -1, 0>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <0, 0, -1>,
        <0, -1, 0>,
        <1, 0, 0>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <0, 0, 1>,
        <0, 1, 0>,
        <1, 0, 0>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <1, 1, 1>,
        <1, 0, 0>,
        <0, 1, 0>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <1, 0, 0>,
        <1, 1, 1>,
        <0, 0, 1>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <0, 1, 0>,
        <0, 0, 1>,
        <1, 1, 1>
    } // tri
    texture { txt001 }
} // object

