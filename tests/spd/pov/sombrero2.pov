// POV-Ray 3 scene file
background { color red 0.078 green 0.361 blue 0.753 }

camera {
    location <0, 5, -8>
    direction <0, -0.529999, 0.847998>
    right     <-0.72794, -0, 0>
    up        <0, 0.617292, 0.385808>
} // camera

light_source {
    <10, 10, -10> color red 1 green 1 blue 1
} // light

#declare txt001 = texture {
    pigment {
        color red 1 green 0.1 blue 0.1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.8
        phong 0.5  phong_size 2.60078
    } // finish
} // texture txt001

object {
    height_field { tga "hf000.tga" }    scale <8, 6, 8>
    translate <-4, -3, -4>
    texture { txt001 }} // object - Height Field

