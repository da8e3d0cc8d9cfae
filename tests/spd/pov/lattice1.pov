// POV-Ray 3 scene file
background { color red 0.078 green 0.361 blue 0.753 }

camera {
    location <0.5, 1, 0.5>
    direction <0, -0.707107, -0.707107>
    right     <1.11111, -0.222222, 0.222222>
    up        <0.31427, 0.785674, -0.785674>
} // camera

light_source {
    <2, 0.5, 0.5> color red 0.408248 green 0.408248 blue 0.408248
} // light

light_source {
    <-1, 0.5, 0.5> color red 0.408248 green 0.408248 blue 0.408248
} // light

light_source {
    <0.5, 2, 0.5> color red 0.408248 green 0.408248 blue 0.408248
} // light

light_source {
    <0.5, -1, 0.5> color red 0.408248 green 0.408248 blue 0.408248
} // light

light_source {
    <0.5, 0.5, 2> color red 0.408248 green 0.408248 blue 0.408248
} // light

light_source {
    <0.5, 0.5, -1> color red 0.408248 green 0.408248 blue 0.408248
} // light

#declare txt001 = texture {
    pigment {
        color red 0.9 green 0.9 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.5  phong_size 3.0827
        reflection 0.5
    } // finish
} // texture txt001

sphere { <0, 0, 0>, 0.25  texture { txt001 } }

#declare txt002 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt002

cone {
    <0.87625, 0, 0>, 0.0625,
    <0.12375, 0, 0>, 0.0625 open
    texture { txt002 }
}

#declare txt003 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt003

cone {
    <0, 0.87625, 0>, 0.0625,
    <0, 0.12375, 0>, 0.0625 open
    texture { txt003 }
}

#declare txt004 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt004

cone {
    <0, 0, 0.87625>, 0.0625,
    <0, 0, 0.12375>, 0.0625 open
    texture { txt004 }
}

#declare txt005 = texture {
    pigment {
        color red 0.9 green 0.9 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.5  phong_size 3.0827
        reflection 0.5
    } // finish
} // texture txt005

sphere { <0, 0, 1>, 0.25  texture { txt005 } }

#declare txt006 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt006

cone {
    <0.87625, 0, 1>, 0.0625,
    <0.12375, 0, 1>, 0.0625 open
    texture { txt006 }
}

#declare txt007 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt007

cone {
    <0, 0.87625, 1>, 0.0625,
    <0, 0.12375, 1>, 0.0625 open
    texture { txt007 }
}

#declare txt008 = texture {
    pigment {
        color red 0.9 green 0.9 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.5  phong_size 3.0827
        reflection 0.5
    } // finish
} // texture txt008

sphere { <0, 1, 0>, 0.25  texture { txt008 } }

#declare txt009 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt009

cone {
    <0.87625, 1, 0>, 0.0625,
    <0.12375, 1, 0>, 0.0625 open
    texture { txt009 }
}

#declare txt010 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt010

cone {
    <0, 1, 0.87625>, 0.0625,
    <0, 1, 0.12375>, 0.0625 open
    texture { txt010 }
}

#declare txt011 = texture {
    pigment {
        color red 0.9 green 0.9 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.5  phong_size 3.0827
        reflection 0.5
    } // finish
} // texture txt011

sphere { <0, 1, 1>, 0.25  texture { txt011 } }

#declare txt012 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt012

cone {
    <0.87625, 1, 1>, 0.0625,
    <0.12375, 1, 1>, 0.0625 open
    texture { txt012 }
}

#declare txt013 = texture {
    pigment {
        color red 0.9 green 0.9 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.5  phong_size 3.0827
        reflection 0.5
    } // finish
} // texture txt013

sphere { <1, 0, 0>, 0.25  texture { txt013 } }

#declare txt014 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt014

cone {
    <1, 0.87625, 0>, 0.0625,
    <1, 0.12375, 0>, 0.0625 open
    texture { txt014 }
}

#declare txt015 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt015

cone {
    <1, 0, 0.87625>, 0.0625,
    <1, 0, 0.12375>, 0.0625 open
    texture { txt015 }
}

#declare txt016 = texture {
    pigment {
        color red 0.9 green 0.9 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.5  phong_size 3.0827
        reflection 0.5
    } // finish
} // texture txt016

sphere { <1, 0, 1>, 0.25  texture { txt016 } }

#declare txt017 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt017

cone {
    <1, 0.87625, 1>, 0.0625,
    <1, 0.12375, 1>, 0.0625 open
    texture { txt017 }
}

#declare txt018 = texture {
    pigment {
        color red 0.9 green 0.9 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.5  phong_size 3.0827
        reflection 0.5
    } // finish
} // texture txt018

sphere { <1, 1, 0>, 0.25  texture { txt018 } }

#declare txt019 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt019

cone {
    <1, 1, 0.87625>, 0.0625,
    <1, 1, 0.12375>, 0.0625 open
    texture { txt019 }
}

#declare txt020 = texture {
    pigment {
        color red 0.9 green 0.9 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.5  phong_size 3.0827
        reflection 0.5
    } // finish
} // texture txt020

sphere { <1, 1, 1>, 0.25  texture { txt020 } }

