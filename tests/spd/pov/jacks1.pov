// POV-Ray 3 scene file
background { color red 0.2 green 0.05 blue 0.2 }

camera {
    location <0, 0, -8>
    direction <0, 0, 1>
    right     <-0.443389, -0, -0>
    up        <0, 0.443389, 0>
} // camera

light_source {
    <-10, 3, -20> color red 1 green 1 blue 1
} // light

#declare txt001 = texture {
    pigment {
        color red 0.737 green 0.561 blue 0.561
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0.1
        diffuse 0.7
        phong 0.4  phong_size 11.1434
        reflection 0.7
    } // finish
} // texture txt001

cone {
    <1, 0, 0>, 0.1,
    <-1, 0, 0>, 0.1 open
 scale <0.75, 0.75, 0.75>     rotate <-31.5667, -17.2294, 10.3141>    texture { txt001 }
}

cone {
    <0, 1, 0>, 0.1,
    <0, -1, 0>, 0.1 open
 scale <0.75, 0.75, 0.75>     rotate <-31.5667, -17.2294, 10.3141>    texture { txt001 }
}

cone {
    <0, 0, 1>, 0.1,
    <0, 0, -1>, 0.1 open
 scale <0.75, 0.75, 0.75>     rotate <-31.5667, -17.2294, 10.3141>    texture { txt001 }
}

sphere { <1, 0, 0>, 0.2  scale <0.75, 0.75, 0.75> rotate <-31.5667, -17.2294, 10.3141> texture { txt001 } }

sphere { <0, 1, 0>, 0.2  scale <0.75, 0.75, 0.75> rotate <-31.5667, -17.2294, 10.3141> texture { txt001 } }

sphere { <0, 0, 1>, 0.2  scale <0.75, 0.75, 0.75> rotate <-31.5667, -17.2294, 10.3141> texture { txt001 } }

sphere { <-1, 0, 0>, 0.2  scale <0.75, 0.75, 0.75> rotate <-31.5667, -17.2294, 10.3141> texture { txt001 } }

sphere { <0, -1, 0>, 0.2  scale <0.75, 0.75, 0.75> rotate <-31.5667, -17.2294, 10.3141> texture { txt001 } }

sphere { <0, 0, -1>, 0.2  scale <0.75, 0.75, 0.75> rotate <-31.5667, -17.2294, 10.3141> texture { txt001 } }

