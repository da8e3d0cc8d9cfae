// POV-Ray 3 scene file
background { color red 0.078 green 0.361 blue 0.753 }

camera {
    location <0.75, 1, 0.75>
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

sphere { <0, 0, 0>, 0.125  texture { txt001 } }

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
    <0.438125, 0, 0>, 0.03125,
    <0.061875, 0, 0>, 0.03125 open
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
    <0, 0.438125, 0>, 0.03125,
    <0, 0.061875, 0>, 0.03125 open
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
    <0, 0, 0.438125>, 0.03125,
    <0, 0, 0.061875>, 0.03125 open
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

sphere { <0, 0, 0.5>, 0.125  texture { txt005 } }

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
    <0.438125, 0, 0.5>, 0.03125,
    <0.061875, 0, 0.5>, 0.03125 open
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
    <0, 0.438125, 0.5>, 0.03125,
    <0, 0.061875, 0.5>, 0.03125 open
    texture { txt007 }
}

#declare txt008 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt008

cone {
    <0, 0, 0.938125>, 0.03125,
    <0, 0, 0.561875>, 0.03125 open
    texture { txt008 }
}

#declare txt009 = texture {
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
} // texture txt009

sphere { <0, 0, 1>, 0.125  texture { txt009 } }

#declare txt010 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt010

cone {
    <0.438125, 0, 1>, 0.03125,
    <0.061875, 0, 1>, 0.03125 open
    texture { txt010 }
}

#declare txt011 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt011

cone {
    <0, 0.438125, 1>, 0.03125,
    <0, 0.061875, 1>, 0.03125 open
    texture { txt011 }
}

#declare txt012 = texture {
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
} // texture txt012

sphere { <0, 0.5, 0>, 0.125  texture { txt012 } }

#declare txt013 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt013

cone {
    <0.438125, 0.5, 0>, 0.03125,
    <0.061875, 0.5, 0>, 0.03125 open
    texture { txt013 }
}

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
    <0, 0.938125, 0>, 0.03125,
    <0, 0.561875, 0>, 0.03125 open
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
    <0, 0.5, 0.438125>, 0.03125,
    <0, 0.5, 0.061875>, 0.03125 open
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

sphere { <0, 0.5, 0.5>, 0.125  texture { txt016 } }

#declare txt017 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt017

cone {
    <0.438125, 0.5, 0.5>, 0.03125,
    <0.061875, 0.5, 0.5>, 0.03125 open
    texture { txt017 }
}

#declare txt018 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt018

cone {
    <0, 0.938125, 0.5>, 0.03125,
    <0, 0.561875, 0.5>, 0.03125 open
    texture { txt018 }
}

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
    <0, 0.5, 0.938125>, 0.03125,
    <0, 0.5, 0.561875>, 0.03125 open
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

sphere { <0, 0.5, 1>, 0.125  texture { txt020 } }

#declare txt021 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt021

cone {
    <0.438125, 0.5, 1>, 0.03125,
    <0.061875, 0.5, 1>, 0.03125 open
    texture { txt021 }
}

#declare txt022 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt022

cone {
    <0, 0.938125, 1>, 0.03125,
    <0, 0.561875, 1>, 0.03125 open
    texture { txt022 }
}

#declare txt023 = texture {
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
} // texture txt023

sphere { <0, 1, 0>, 0.125  texture { txt023 } }

#declare txt024 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt024

cone {
    <0.438125, 1, 0>, 0.03125,
    <0.061875, 1, 0>, 0.03125 open
    texture { txt024 }
}

#declare txt025 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt025

cone {
    <0, 1, 0.438125>, 0.03125,
    <0, 1, 0.061875>, 0.03125 open
    texture { txt025 }
}

#declare txt026 = texture {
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
} // texture txt026

sphere { <0, 1, 0.5>, 0.125  texture { txt026 } }

#declare txt027 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt027

cone {
    <0.438125, 1, 0.5>, 0.03125,
    <0.061875, 1, 0.5>, 0.03125 open
    texture { txt027 }
}

#declare txt028 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt028

cone {
    <0, 1, 0.938125>, 0.03125,
    <0, 1, 0.561875>, 0.03125 open
    texture { txt028 }
}

#declare txt029 = texture {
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
} // texture txt029

sphere { <0, 1, 1>, 0.125  texture { txt029 } }

#declare txt030 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt030

cone {
    <0.438125, 1, 1>, 0.03125,
    <0.061875, 1, 1>, 0.03125 open
    texture { txt030 }
}

#declare txt031 = texture {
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
} // texture txt031

sphere { <0.5, 0, 0>, 0.125  texture { txt031 } }

#declare txt032 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt032

cone {
    <0.938125, 0, 0>, 0.03125,
    <0.561875, 0, 0>, 0.03125 open
    texture { txt032 }
}

#declare txt033 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt033

cone {
    <0.5, 0.438125, 0>, 0.03125,
    <0.5, 0.061875, 0>, 0.03125 open
    texture { txt033 }
}

#declare txt034 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt034

cone {
    <0.5, 0, 0.438125>, 0.03125,
    <0.5, 0, 0.061875>, 0.03125 open
    texture { txt034 }
}

#declare txt035 = texture {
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
} // texture txt035

sphere { <0.5, 0, 0.5>, 0.125  texture { txt035 } }

#declare txt036 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt036

cone {
    <0.938125, 0, 0.5>, 0.03125,
    <0.561875, 0, 0.5>, 0.03125 open
    texture { txt036 }
}

#declare txt037 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt037

cone {
    <0.5, 0.438125, 0.5>, 0.03125,
    <0.5, 0.061875, 0.5>, 0.03125 open
    texture { txt037 }
}

#declare txt038 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt038

cone {
    <0.5, 0, 0.938125>, 0.03125,
    <0.5, 0, 0.561875>, 0.03125 open
    texture { txt038 }
}

#declare txt039 = texture {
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
} // texture txt039

sphere { <0.5, 0, 1>, 0.125  texture { txt039 } }

#declare txt040 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt040

cone {
    <0.938125, 0, 1>, 0.03125,
    <0.561875, 0, 1>, 0.03125 open
    texture { txt040 }
}

#declare txt041 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt041

cone {
    <0.5, 0.438125, 1>, 0.03125,
    <0.5, 0.061875, 1>, 0.03125 open
    texture { txt041 }
}

#declare txt042 = texture {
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
} // texture txt042

sphere { <0.5, 0.5, 0>, 0.125  texture { txt042 } }

#declare txt043 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt043

cone {
    <0.938125, 0.5, 0>, 0.03125,
    <0.561875, 0.5, 0>, 0.03125 open
    texture { txt043 }
}

#declare txt044 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt044

cone {
    <0.5, 0.938125, 0>, 0.03125,
    <0.5, 0.561875, 0>, 0.03125 open
    texture { txt044 }
}

#declare txt045 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt045

cone {
    <0.5, 0.5, 0.438125>, 0.03125,
    <0.5, 0.5, 0.061875>, 0.03125 open
    texture { txt045 }
}

#declare txt046 = texture {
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
} // texture txt046

sphere { <0.5, 0.5, 0.5>, 0.125  texture { txt046 } }

#declare txt047 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt047

cone {
    <0.938125, 0.5, 0.5>, 0.03125,
    <0.561875, 0.5, 0.5>, 0.03125 open
    texture { txt047 }
}

#declare txt048 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt048

cone {
    <0.5, 0.938125, 0.5>, 0.03125,
    <0.5, 0.561875, 0.5>, 0.03125 open
    texture { txt048 }
}

#declare txt049 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt049

cone {
    <0.5, 0.5, 0.938125>, 0.03125,
    <0.5, 0.5, 0.561875>, 0.03125 open
    texture { txt049 }
}

#declare txt050 = texture {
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
} // texture txt050

sphere { <0.5, 0.5, 1>, 0.125  texture { txt050 } }

#declare txt051 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt051

cone {
    <0.938125, 0.5, 1>, 0.03125,
    <0.561875, 0.5, 1>, 0.03125 open
    texture { txt051 }
}

#declare txt052 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt052

cone {
    <0.5, 0.938125, 1>, 0.03125,
    <0.5, 0.561875, 1>, 0.03125 open
    texture { txt052 }
}

#declare txt053 = texture {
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
} // texture txt053

sphere { <0.5, 1, 0>, 0.125  texture { txt053 } }

#declare txt054 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt054

cone {
    <0.938125, 1, 0>, 0.03125,
    <0.561875, 1, 0>, 0.03125 open
    texture { txt054 }
}

#declare txt055 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt055

cone {
    <0.5, 1, 0.438125>, 0.03125,
    <0.5, 1, 0.061875>, 0.03125 open
    texture { txt055 }
}

#declare txt056 = texture {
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
} // texture txt056

sphere { <0.5, 1, 0.5>, 0.125  texture { txt056 } }

#declare txt057 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt057

cone {
    <0.938125, 1, 0.5>, 0.03125,
    <0.561875, 1, 0.5>, 0.03125 open
    texture { txt057 }
}

#declare txt058 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt058

cone {
    <0.5, 1, 0.938125>, 0.03125,
    <0.5, 1, 0.561875>, 0.03125 open
    texture { txt058 }
}

#declare txt059 = texture {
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
} // texture txt059

sphere { <0.5, 1, 1>, 0.125  texture { txt059 } }

#declare txt060 = texture {
    pigment {
        color red 0.9 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt060

cone {
    <0.938125, 1, 1>, 0.03125,
    <0.561875, 1, 1>, 0.03125 open
    texture { txt060 }
}

#declare txt061 = texture {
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
} // texture txt061

sphere { <1, 0, 0>, 0.125  texture { txt061 } }

#declare txt062 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt062

cone {
    <1, 0.438125, 0>, 0.03125,
    <1, 0.061875, 0>, 0.03125 open
    texture { txt062 }
}

#declare txt063 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt063

cone {
    <1, 0, 0.438125>, 0.03125,
    <1, 0, 0.061875>, 0.03125 open
    texture { txt063 }
}

#declare txt064 = texture {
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
} // texture txt064

sphere { <1, 0, 0.5>, 0.125  texture { txt064 } }

#declare txt065 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt065

cone {
    <1, 0.438125, 0.5>, 0.03125,
    <1, 0.061875, 0.5>, 0.03125 open
    texture { txt065 }
}

#declare txt066 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt066

cone {
    <1, 0, 0.938125>, 0.03125,
    <1, 0, 0.561875>, 0.03125 open
    texture { txt066 }
}

#declare txt067 = texture {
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
} // texture txt067

sphere { <1, 0, 1>, 0.125  texture { txt067 } }

#declare txt068 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt068

cone {
    <1, 0.438125, 1>, 0.03125,
    <1, 0.061875, 1>, 0.03125 open
    texture { txt068 }
}

#declare txt069 = texture {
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
} // texture txt069

sphere { <1, 0.5, 0>, 0.125  texture { txt069 } }

#declare txt070 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt070

cone {
    <1, 0.938125, 0>, 0.03125,
    <1, 0.561875, 0>, 0.03125 open
    texture { txt070 }
}

#declare txt071 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt071

cone {
    <1, 0.5, 0.438125>, 0.03125,
    <1, 0.5, 0.061875>, 0.03125 open
    texture { txt071 }
}

#declare txt072 = texture {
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
} // texture txt072

sphere { <1, 0.5, 0.5>, 0.125  texture { txt072 } }

#declare txt073 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt073

cone {
    <1, 0.938125, 0.5>, 0.03125,
    <1, 0.561875, 0.5>, 0.03125 open
    texture { txt073 }
}

#declare txt074 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt074

cone {
    <1, 0.5, 0.938125>, 0.03125,
    <1, 0.5, 0.561875>, 0.03125 open
    texture { txt074 }
}

#declare txt075 = texture {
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
} // texture txt075

sphere { <1, 0.5, 1>, 0.125  texture { txt075 } }

#declare txt076 = texture {
    pigment {
        color red 0.1 green 0.9 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt076

cone {
    <1, 0.938125, 1>, 0.03125,
    <1, 0.561875, 1>, 0.03125 open
    texture { txt076 }
}

#declare txt077 = texture {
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
} // texture txt077

sphere { <1, 1, 0>, 0.125  texture { txt077 } }

#declare txt078 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt078

cone {
    <1, 1, 0.438125>, 0.03125,
    <1, 1, 0.061875>, 0.03125 open
    texture { txt078 }
}

#declare txt079 = texture {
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
} // texture txt079

sphere { <1, 1, 0.5>, 0.125  texture { txt079 } }

#declare txt080 = texture {
    pigment {
        color red 0.1 green 0.1 blue 0.9
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.99
    } // finish
} // texture txt080

cone {
    <1, 1, 0.938125>, 0.03125,
    <1, 1, 0.561875>, 0.03125 open
    texture { txt080 }
}

#declare txt081 = texture {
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
} // texture txt081

sphere { <1, 1, 1>, 0.125  texture { txt081 } }

