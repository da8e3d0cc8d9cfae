// POV-Ray 3 scene file
background { color red 0.078 green 0.361 blue 0.753 }

camera {
    location <-1, -2.61313, 0.5>
    direction <0, 1, 0>
    right     <0.828427, -0, -0>
    up        <0, -0, 0.828427>
} // camera

light_source {
    <3, -2.61313, 3> color red 0.57735 green 0.57735 blue 0.57735
} // light

light_source {
    <-4, -2.61313, 1> color red 0.57735 green 0.57735 blue 0.57735
} // light

light_source {
    <2, -2.61313, -4> color red 0.57735 green 0.57735 blue 0.57735
} // light

#declare txt001 = texture {
    pigment {
        color red 1 green 1 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 1
    } // finish
} // texture txt001

object {
    triangle {
        <3.37286, 7.83938, 4.87286>,
        <-5.37286, 7.83938, -3.87286>,
        <3.37286, 7.83938, -3.87286>
    } // tri
    texture { txt001 }
} // object

object {
    triangle {
        <3.37286, 7.83938, 4.87286>,
        <-5.37286, 7.83938, 4.87286>,
        <-5.37286, 7.83938, -3.87286>
    } // tri
    texture { txt001 }
} // object

#declare txt002 = texture {
    pigment {
        color red 1 green 0 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt002

cone {
    <0.287693, 1.7277, 0>, 0.07412,
    <0.930995, 2.61313, 0>, 0.07412 open
    texture { txt002 }
}

sphere { <0.930995, 2.61313, 0>, 0.07412  texture { txt002 } }

cone {
    <0.930995, 2.61313, 0>, 0.07412,
    <0.287693, 3.49855, 0>, 0.07412 open
    texture { txt002 }
}

sphere { <0.287693, 3.49855, 0>, 0.07412  texture { txt002 } }

cone {
    <0.287693, 3.49855, 0>, 0.07412,
    <-0.753191, 3.16035, 0>, 0.07412 open
    texture { txt002 }
}

sphere { <-0.753191, 3.16035, 0>, 0.07412  texture { txt002 } }

cone {
    <-0.753191, 3.16035, 0>, 0.07412,
    <-0.753191, 2.0659, 0>, 0.07412 open
    texture { txt002 }
}

sphere { <-0.753191, 2.0659, 0>, 0.07412  texture { txt002 } }

cone {
    <-0.753191, 2.0659, 0>, 0.07412,
    <0.287693, 1.7277, 0>, 0.07412 open
    texture { txt002 }
}

sphere { <0.287693, 1.7277, 0>, 0.07412  texture { txt002 } }

#declare txt003 = texture {
    pigment {
        color red 0 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt003

cone {
    <0.465497, 2.46188, -0.791951>, 0.07412,
    <0.753191, 3.16035, 0>, 0.07412 open
    texture { txt003 }
}

sphere { <0.753191, 3.16035, 0>, 0.07412  texture { txt003 } }

cone {
    <0.753191, 3.16035, 0>, 0.07412,
    <-2.22045e-16, 3.10258, 0.791951>, 0.07412 open
    texture { txt003 }
}

sphere { <-2.22045e-16, 3.10258, 0.791951>, 0.07412  texture { txt003 } }

cone {
    <-2.22045e-16, 3.10258, 0.791951>, 0.07412,
    <-0.753191, 2.3684, 0.489453>, 0.07412 open
    texture { txt003 }
}

sphere { <-0.753191, 2.3684, 0.489453>, 0.07412  texture { txt003 } }

cone {
    <-0.753191, 2.3684, 0.489453>, 0.07412,
    <-0.465497, 1.97242, -0.489453>, 0.07412 open
    texture { txt003 }
}

sphere { <-0.465497, 1.97242, -0.489453>, 0.07412  texture { txt003 } }

cone {
    <-0.465497, 1.97242, -0.489453>, 0.07412,
    <0.465497, 2.46188, -0.791951>, 0.07412 open
    texture { txt003 }
}

sphere { <0.465497, 2.46188, -0.791951>, 0.07412  texture { txt003 } }

#declare txt004 = texture {
    pigment {
        color red 0 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt004

cone {
    <0.287693, 3.0091, -0.791951>, 0.07412,
    <-0.287693, 3.49855, 0>, 0.07412 open
    texture { txt004 }
}

sphere { <-0.287693, 3.49855, 0>, 0.07412  texture { txt004 } }

cone {
    <-0.287693, 3.49855, 0>, 0.07412,
    <-0.465497, 2.76438, 0.791951>, 0.07412 open
    texture { txt004 }
}

sphere { <-0.465497, 2.76438, 0.791951>, 0.07412  texture { txt004 } }

cone {
    <-0.465497, 2.76438, 0.791951>, 0.07412,
    <-3.88578e-16, 1.82117, 0.489453>, 0.07412 open
    texture { txt004 }
}

sphere { <-3.88578e-16, 1.82117, 0.489453>, 0.07412  texture { txt004 } }

cone {
    <-3.88578e-16, 1.82117, 0.489453>, 0.07412,
    <0.465497, 1.97242, -0.489453>, 0.07412 open
    texture { txt004 }
}

sphere { <0.465497, 1.97242, -0.489453>, 0.07412  texture { txt004 } }

cone {
    <0.465497, 1.97242, -0.489453>, 0.07412,
    <0.287693, 3.0091, -0.791951>, 0.07412 open
    texture { txt004 }
}

sphere { <0.287693, 3.0091, -0.791951>, 0.07412  texture { txt004 } }

#declare txt005 = texture {
    pigment {
        color red 0 green 1 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt005

cone {
    <-0.287693, 3.0091, -0.791951>, 0.07412,
    <-0.930995, 2.61313, 0>, 0.07412 open
    texture { txt005 }
}

sphere { <-0.930995, 2.61313, 0>, 0.07412  texture { txt005 } }

cone {
    <-0.930995, 2.61313, 0>, 0.07412,
    <-0.287693, 2.21715, 0.791951>, 0.07412 open
    texture { txt005 }
}

sphere { <-0.287693, 2.21715, 0.791951>, 0.07412  texture { txt005 } }

cone {
    <-0.287693, 2.21715, 0.791951>, 0.07412,
    <0.753191, 2.3684, 0.489453>, 0.07412 open
    texture { txt005 }
}

sphere { <0.753191, 2.3684, 0.489453>, 0.07412  texture { txt005 } }

cone {
    <0.753191, 2.3684, 0.489453>, 0.07412,
    <0.753191, 2.85785, -0.489453>, 0.07412 open
    texture { txt005 }
}

sphere { <0.753191, 2.85785, -0.489453>, 0.07412  texture { txt005 } }

cone {
    <0.753191, 2.85785, -0.489453>, 0.07412,
    <-0.287693, 3.0091, -0.791951>, 0.07412 open
    texture { txt005 }
}

sphere { <-0.287693, 3.0091, -0.791951>, 0.07412  texture { txt005 } }

#declare txt006 = texture {
    pigment {
        color red 1 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt006

cone {
    <-0.465497, 2.46188, -0.791951>, 0.07412,
    <-0.287693, 1.7277, 0>, 0.07412 open
    texture { txt006 }
}

sphere { <-0.287693, 1.7277, 0>, 0.07412  texture { txt006 } }

cone {
    <-0.287693, 1.7277, 0>, 0.07412,
    <0.287693, 2.21715, 0.791951>, 0.07412 open
    texture { txt006 }
}

sphere { <0.287693, 2.21715, 0.791951>, 0.07412  texture { txt006 } }

cone {
    <0.287693, 2.21715, 0.791951>, 0.07412,
    <0.465497, 3.25383, 0.489453>, 0.07412 open
    texture { txt006 }
}

sphere { <0.465497, 3.25383, 0.489453>, 0.07412  texture { txt006 } }

cone {
    <0.465497, 3.25383, 0.489453>, 0.07412,
    <-5.55112e-17, 3.40508, -0.489453>, 0.07412 open
    texture { txt006 }
}

sphere { <-5.55112e-17, 3.40508, -0.489453>, 0.07412  texture { txt006 } }

cone {
    <-5.55112e-17, 3.40508, -0.489453>, 0.07412,
    <-0.465497, 2.46188, -0.791951>, 0.07412 open
    texture { txt006 }
}

sphere { <-0.465497, 2.46188, -0.791951>, 0.07412  texture { txt006 } }

#declare txt007 = texture {
    pigment {
        color red 1 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt007

cone {
    <-5.55112e-16, 2.12367, -0.791951>, 0.07412,
    <0.753191, 2.0659, 0>, 0.07412 open
    texture { txt007 }
}

sphere { <0.753191, 2.0659, 0>, 0.07412  texture { txt007 } }

cone {
    <0.753191, 2.0659, 0>, 0.07412,
    <0.465497, 2.76438, 0.791951>, 0.07412 open
    texture { txt007 }
}

sphere { <0.465497, 2.76438, 0.791951>, 0.07412  texture { txt007 } }

cone {
    <0.465497, 2.76438, 0.791951>, 0.07412,
    <-0.465497, 3.25383, 0.489453>, 0.07412 open
    texture { txt007 }
}

sphere { <-0.465497, 3.25383, 0.489453>, 0.07412  texture { txt007 } }

cone {
    <-0.465497, 3.25383, 0.489453>, 0.07412,
    <-0.753191, 2.85785, -0.489453>, 0.07412 open
    texture { txt007 }
}

sphere { <-0.753191, 2.85785, -0.489453>, 0.07412  texture { txt007 } }

cone {
    <-0.753191, 2.85785, -0.489453>, 0.07412,
    <-5.55112e-16, 2.12367, -0.791951>, 0.07412 open
    texture { txt007 }
}

sphere { <-5.55112e-16, 2.12367, -0.791951>, 0.07412  texture { txt007 } }

#declare txt008 = texture {
    pigment {
        color red 1 green 0 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt008

cone {
    <-0.712307, 4.34082, -1>, 0.07412,
    <-0.0690053, 5.22625, -1>, 0.07412 open
    texture { txt008 }
}

sphere { <-0.0690053, 5.22625, -1>, 0.07412  texture { txt008 } }

cone {
    <-0.0690053, 5.22625, -1>, 0.07412,
    <-0.712307, 6.11168, -1>, 0.07412 open
    texture { txt008 }
}

sphere { <-0.712307, 6.11168, -1>, 0.07412  texture { txt008 } }

cone {
    <-0.712307, 6.11168, -1>, 0.07412,
    <-1.75319, 5.77348, -1>, 0.07412 open
    texture { txt008 }
}

sphere { <-1.75319, 5.77348, -1>, 0.07412  texture { txt008 } }

cone {
    <-1.75319, 5.77348, -1>, 0.07412,
    <-1.75319, 4.67903, -1>, 0.07412 open
    texture { txt008 }
}

sphere { <-1.75319, 4.67903, -1>, 0.07412  texture { txt008 } }

cone {
    <-1.75319, 4.67903, -1>, 0.07412,
    <-0.712307, 4.34082, -1>, 0.07412 open
    texture { txt008 }
}

sphere { <-0.712307, 4.34082, -1>, 0.07412  texture { txt008 } }

#declare txt009 = texture {
    pigment {
        color red 0 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt009

cone {
    <-0.534503, 5.075, -1.79195>, 0.07412,
    <-0.246809, 5.77348, -1>, 0.07412 open
    texture { txt009 }
}

sphere { <-0.246809, 5.77348, -1>, 0.07412  texture { txt009 } }

cone {
    <-0.246809, 5.77348, -1>, 0.07412,
    <-1, 5.7157, -0.208049>, 0.07412 open
    texture { txt009 }
}

sphere { <-1, 5.7157, -0.208049>, 0.07412  texture { txt009 } }

cone {
    <-1, 5.7157, -0.208049>, 0.07412,
    <-1.75319, 4.98153, -0.510547>, 0.07412 open
    texture { txt009 }
}

sphere { <-1.75319, 4.98153, -0.510547>, 0.07412  texture { txt009 } }

cone {
    <-1.75319, 4.98153, -0.510547>, 0.07412,
    <-1.4655, 4.58555, -1.48945>, 0.07412 open
    texture { txt009 }
}

sphere { <-1.4655, 4.58555, -1.48945>, 0.07412  texture { txt009 } }

cone {
    <-1.4655, 4.58555, -1.48945>, 0.07412,
    <-0.534503, 5.075, -1.79195>, 0.07412 open
    texture { txt009 }
}

sphere { <-0.534503, 5.075, -1.79195>, 0.07412  texture { txt009 } }

#declare txt010 = texture {
    pigment {
        color red 0 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt010

cone {
    <-0.712307, 5.62223, -1.79195>, 0.07412,
    <-1.28769, 6.11168, -1>, 0.07412 open
    texture { txt010 }
}

sphere { <-1.28769, 6.11168, -1>, 0.07412  texture { txt010 } }

cone {
    <-1.28769, 6.11168, -1>, 0.07412,
    <-1.4655, 5.3775, -0.208049>, 0.07412 open
    texture { txt010 }
}

sphere { <-1.4655, 5.3775, -0.208049>, 0.07412  texture { txt010 } }

cone {
    <-1.4655, 5.3775, -0.208049>, 0.07412,
    <-1, 4.4343, -0.510547>, 0.07412 open
    texture { txt010 }
}

sphere { <-1, 4.4343, -0.510547>, 0.07412  texture { txt010 } }

cone {
    <-1, 4.4343, -0.510547>, 0.07412,
    <-0.534503, 4.58555, -1.48945>, 0.07412 open
    texture { txt010 }
}

sphere { <-0.534503, 4.58555, -1.48945>, 0.07412  texture { txt010 } }

cone {
    <-0.534503, 4.58555, -1.48945>, 0.07412,
    <-0.712307, 5.62223, -1.79195>, 0.07412 open
    texture { txt010 }
}

sphere { <-0.712307, 5.62223, -1.79195>, 0.07412  texture { txt010 } }

#declare txt011 = texture {
    pigment {
        color red 0 green 1 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt011

cone {
    <-1.28769, 5.62223, -1.79195>, 0.07412,
    <-1.93099, 5.22625, -1>, 0.07412 open
    texture { txt011 }
}

sphere { <-1.93099, 5.22625, -1>, 0.07412  texture { txt011 } }

cone {
    <-1.93099, 5.22625, -1>, 0.07412,
    <-1.28769, 4.83028, -0.208049>, 0.07412 open
    texture { txt011 }
}

sphere { <-1.28769, 4.83028, -0.208049>, 0.07412  texture { txt011 } }

cone {
    <-1.28769, 4.83028, -0.208049>, 0.07412,
    <-0.246809, 4.98153, -0.510547>, 0.07412 open
    texture { txt011 }
}

sphere { <-0.246809, 4.98153, -0.510547>, 0.07412  texture { txt011 } }

cone {
    <-0.246809, 4.98153, -0.510547>, 0.07412,
    <-0.246809, 5.47098, -1.48945>, 0.07412 open
    texture { txt011 }
}

sphere { <-0.246809, 5.47098, -1.48945>, 0.07412  texture { txt011 } }

cone {
    <-0.246809, 5.47098, -1.48945>, 0.07412,
    <-1.28769, 5.62223, -1.79195>, 0.07412 open
    texture { txt011 }
}

sphere { <-1.28769, 5.62223, -1.79195>, 0.07412  texture { txt011 } }

#declare txt012 = texture {
    pigment {
        color red 1 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt012

cone {
    <-1.4655, 5.075, -1.79195>, 0.07412,
    <-1.28769, 4.34082, -1>, 0.07412 open
    texture { txt012 }
}

sphere { <-1.28769, 4.34082, -1>, 0.07412  texture { txt012 } }

cone {
    <-1.28769, 4.34082, -1>, 0.07412,
    <-0.712307, 4.83028, -0.208049>, 0.07412 open
    texture { txt012 }
}

sphere { <-0.712307, 4.83028, -0.208049>, 0.07412  texture { txt012 } }

cone {
    <-0.712307, 4.83028, -0.208049>, 0.07412,
    <-0.534503, 5.86695, -0.510547>, 0.07412 open
    texture { txt012 }
}

sphere { <-0.534503, 5.86695, -0.510547>, 0.07412  texture { txt012 } }

cone {
    <-0.534503, 5.86695, -0.510547>, 0.07412,
    <-1, 6.0182, -1.48945>, 0.07412 open
    texture { txt012 }
}

sphere { <-1, 6.0182, -1.48945>, 0.07412  texture { txt012 } }

cone {
    <-1, 6.0182, -1.48945>, 0.07412,
    <-1.4655, 5.075, -1.79195>, 0.07412 open
    texture { txt012 }
}

sphere { <-1.4655, 5.075, -1.79195>, 0.07412  texture { txt012 } }

#declare txt013 = texture {
    pigment {
        color red 1 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt013

cone {
    <-1, 4.7368, -1.79195>, 0.07412,
    <-0.246809, 4.67903, -1>, 0.07412 open
    texture { txt013 }
}

sphere { <-0.246809, 4.67903, -1>, 0.07412  texture { txt013 } }

cone {
    <-0.246809, 4.67903, -1>, 0.07412,
    <-0.534503, 5.3775, -0.208049>, 0.07412 open
    texture { txt013 }
}

sphere { <-0.534503, 5.3775, -0.208049>, 0.07412  texture { txt013 } }

cone {
    <-0.534503, 5.3775, -0.208049>, 0.07412,
    <-1.4655, 5.86695, -0.510547>, 0.07412 open
    texture { txt013 }
}

sphere { <-1.4655, 5.86695, -0.510547>, 0.07412  texture { txt013 } }

cone {
    <-1.4655, 5.86695, -0.510547>, 0.07412,
    <-1.75319, 5.47098, -1.48945>, 0.07412 open
    texture { txt013 }
}

sphere { <-1.75319, 5.47098, -1.48945>, 0.07412  texture { txt013 } }

cone {
    <-1.75319, 5.47098, -1.48945>, 0.07412,
    <-1, 4.7368, -1.79195>, 0.07412 open
    texture { txt013 }
}

sphere { <-1, 4.7368, -1.79195>, 0.07412  texture { txt013 } }

#declare txt014 = texture {
    pigment {
        color red 1 green 0 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt014

cone {
    <1.28769, 4.34082, -1>, 0.07412,
    <1.93099, 5.22625, -1>, 0.07412 open
    texture { txt014 }
}

sphere { <1.93099, 5.22625, -1>, 0.07412  texture { txt014 } }

cone {
    <1.93099, 5.22625, -1>, 0.07412,
    <1.28769, 6.11168, -1>, 0.07412 open
    texture { txt014 }
}

sphere { <1.28769, 6.11168, -1>, 0.07412  texture { txt014 } }

cone {
    <1.28769, 6.11168, -1>, 0.07412,
    <0.246809, 5.77348, -1>, 0.07412 open
    texture { txt014 }
}

sphere { <0.246809, 5.77348, -1>, 0.07412  texture { txt014 } }

cone {
    <0.246809, 5.77348, -1>, 0.07412,
    <0.246809, 4.67903, -1>, 0.07412 open
    texture { txt014 }
}

sphere { <0.246809, 4.67903, -1>, 0.07412  texture { txt014 } }

cone {
    <0.246809, 4.67903, -1>, 0.07412,
    <1.28769, 4.34082, -1>, 0.07412 open
    texture { txt014 }
}

sphere { <1.28769, 4.34082, -1>, 0.07412  texture { txt014 } }

#declare txt015 = texture {
    pigment {
        color red 0 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt015

cone {
    <1.4655, 5.075, -1.79195>, 0.07412,
    <1.75319, 5.77348, -1>, 0.07412 open
    texture { txt015 }
}

sphere { <1.75319, 5.77348, -1>, 0.07412  texture { txt015 } }

cone {
    <1.75319, 5.77348, -1>, 0.07412,
    <1, 5.7157, -0.208049>, 0.07412 open
    texture { txt015 }
}

sphere { <1, 5.7157, -0.208049>, 0.07412  texture { txt015 } }

cone {
    <1, 5.7157, -0.208049>, 0.07412,
    <0.246809, 4.98153, -0.510547>, 0.07412 open
    texture { txt015 }
}

sphere { <0.246809, 4.98153, -0.510547>, 0.07412  texture { txt015 } }

cone {
    <0.246809, 4.98153, -0.510547>, 0.07412,
    <0.534503, 4.58555, -1.48945>, 0.07412 open
    texture { txt015 }
}

sphere { <0.534503, 4.58555, -1.48945>, 0.07412  texture { txt015 } }

cone {
    <0.534503, 4.58555, -1.48945>, 0.07412,
    <1.4655, 5.075, -1.79195>, 0.07412 open
    texture { txt015 }
}

sphere { <1.4655, 5.075, -1.79195>, 0.07412  texture { txt015 } }

#declare txt016 = texture {
    pigment {
        color red 0 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt016

cone {
    <1.28769, 5.62223, -1.79195>, 0.07412,
    <0.712307, 6.11168, -1>, 0.07412 open
    texture { txt016 }
}

sphere { <0.712307, 6.11168, -1>, 0.07412  texture { txt016 } }

cone {
    <0.712307, 6.11168, -1>, 0.07412,
    <0.534503, 5.3775, -0.208049>, 0.07412 open
    texture { txt016 }
}

sphere { <0.534503, 5.3775, -0.208049>, 0.07412  texture { txt016 } }

cone {
    <0.534503, 5.3775, -0.208049>, 0.07412,
    <1, 4.4343, -0.510547>, 0.07412 open
    texture { txt016 }
}

sphere { <1, 4.4343, -0.510547>, 0.07412  texture { txt016 } }

cone {
    <1, 4.4343, -0.510547>, 0.07412,
    <1.4655, 4.58555, -1.48945>, 0.07412 open
    texture { txt016 }
}

sphere { <1.4655, 4.58555, -1.48945>, 0.07412  texture { txt016 } }

cone {
    <1.4655, 4.58555, -1.48945>, 0.07412,
    <1.28769, 5.62223, -1.79195>, 0.07412 open
    texture { txt016 }
}

sphere { <1.28769, 5.62223, -1.79195>, 0.07412  texture { txt016 } }

#declare txt017 = texture {
    pigment {
        color red 0 green 1 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt017

cone {
    <0.712307, 5.62223, -1.79195>, 0.07412,
    <0.0690053, 5.22625, -1>, 0.07412 open
    texture { txt017 }
}

sphere { <0.0690053, 5.22625, -1>, 0.07412  texture { txt017 } }

cone {
    <0.0690053, 5.22625, -1>, 0.07412,
    <0.712307, 4.83028, -0.208049>, 0.07412 open
    texture { txt017 }
}

sphere { <0.712307, 4.83028, -0.208049>, 0.07412  texture { txt017 } }

cone {
    <0.712307, 4.83028, -0.208049>, 0.07412,
    <1.75319, 4.98153, -0.510547>, 0.07412 open
    texture { txt017 }
}

sphere { <1.75319, 4.98153, -0.510547>, 0.07412  texture { txt017 } }

cone {
    <1.75319, 4.98153, -0.510547>, 0.07412,
    <1.75319, 5.47098, -1.48945>, 0.07412 open
    texture { txt017 }
}

sphere { <1.75319, 5.47098, -1.48945>, 0.07412  texture { txt017 } }

cone {
    <1.75319, 5.47098, -1.48945>, 0.07412,
    <0.712307, 5.62223, -1.79195>, 0.07412 open
    texture { txt017 }
}

sphere { <0.712307, 5.62223, -1.79195>, 0.07412  texture { txt017 } }

#declare txt018 = texture {
    pigment {
        color red 1 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt018

cone {
    <0.534503, 5.075, -1.79195>, 0.07412,
    <0.712307, 4.34082, -1>, 0.07412 open
    texture { txt018 }
}

sphere { <0.712307, 4.34082, -1>, 0.07412  texture { txt018 } }

cone {
    <0.712307, 4.34082, -1>, 0.07412,
    <1.28769, 4.83028, -0.208049>, 0.07412 open
    texture { txt018 }
}

sphere { <1.28769, 4.83028, -0.208049>, 0.07412  texture { txt018 } }

cone {
    <1.28769, 4.83028, -0.208049>, 0.07412,
    <1.4655, 5.86695, -0.510547>, 0.07412 open
    texture { txt018 }
}

sphere { <1.4655, 5.86695, -0.510547>, 0.07412  texture { txt018 } }

cone {
    <1.4655, 5.86695, -0.510547>, 0.07412,
    <1, 6.0182, -1.48945>, 0.07412 open
    texture { txt018 }
}

sphere { <1, 6.0182, -1.48945>, 0.07412  texture { txt018 } }

cone {
    <1, 6.0182, -1.48945>, 0.07412,
    <0.534503, 5.075, -1.79195>, 0.07412 open
    texture { txt018 }
}

sphere { <0.534503, 5.075, -1.79195>, 0.07412  texture { txt018 } }

#declare txt019 = texture {
    pigment {
        color red 1 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt019

cone {
    <1, 4.7368, -1.79195>, 0.07412,
    <1.75319, 4.67903, -1>, 0.07412 open
    texture { txt019 }
}

sphere { <1.75319, 4.67903, -1>, 0.07412  texture { txt019 } }

cone {
    <1.75319, 4.67903, -1>, 0.07412,
    <1.4655, 5.3775, -0.208049>, 0.07412 open
    texture { txt019 }
}

sphere { <1.4655, 5.3775, -0.208049>, 0.07412  texture { txt019 } }

cone {
    <1.4655, 5.3775, -0.208049>, 0.07412,
    <0.534503, 5.86695, -0.510547>, 0.07412 open
    texture { txt019 }
}

sphere { <0.534503, 5.86695, -0.510547>, 0.07412  texture { txt019 } }

cone {
    <0.534503, 5.86695, -0.510547>, 0.07412,
    <0.246809, 5.47098, -1.48945>, 0.07412 open
    texture { txt019 }
}

sphere { <0.246809, 5.47098, -1.48945>, 0.07412  texture { txt019 } }

cone {
    <0.246809, 5.47098, -1.48945>, 0.07412,
    <1, 4.7368, -1.79195>, 0.07412 open
    texture { txt019 }
}

sphere { <1, 4.7368, -1.79195>, 0.07412  texture { txt019 } }

#declare txt020 = texture {
    pigment {
        color red 1 green 0 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt020

cone {
    <-0.712307, 4.34082, 1>, 0.07412,
    <-0.0690053, 5.22625, 1>, 0.07412 open
    texture { txt020 }
}

sphere { <-0.0690053, 5.22625, 1>, 0.07412  texture { txt020 } }

cone {
    <-0.0690053, 5.22625, 1>, 0.07412,
    <-0.712307, 6.11168, 1>, 0.07412 open
    texture { txt020 }
}

sphere { <-0.712307, 6.11168, 1>, 0.07412  texture { txt020 } }

cone {
    <-0.712307, 6.11168, 1>, 0.07412,
    <-1.75319, 5.77348, 1>, 0.07412 open
    texture { txt020 }
}

sphere { <-1.75319, 5.77348, 1>, 0.07412  texture { txt020 } }

cone {
    <-1.75319, 5.77348, 1>, 0.07412,
    <-1.75319, 4.67903, 1>, 0.07412 open
    texture { txt020 }
}

sphere { <-1.75319, 4.67903, 1>, 0.07412  texture { txt020 } }

cone {
    <-1.75319, 4.67903, 1>, 0.07412,
    <-0.712307, 4.34082, 1>, 0.07412 open
    texture { txt020 }
}

sphere { <-0.712307, 4.34082, 1>, 0.07412  texture { txt020 } }

#declare txt021 = texture {
    pigment {
        color red 0 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt021

cone {
    <-0.534503, 5.075, 0.208049>, 0.07412,
    <-0.246809, 5.77348, 1>, 0.07412 open
    texture { txt021 }
}

sphere { <-0.246809, 5.77348, 1>, 0.07412  texture { txt021 } }

cone {
    <-0.246809, 5.77348, 1>, 0.07412,
    <-1, 5.7157, 1.79195>, 0.07412 open
    texture { txt021 }
}

sphere { <-1, 5.7157, 1.79195>, 0.07412  texture { txt021 } }

cone {
    <-1, 5.7157, 1.79195>, 0.07412,
    <-1.75319, 4.98153, 1.48945>, 0.07412 open
    texture { txt021 }
}

sphere { <-1.75319, 4.98153, 1.48945>, 0.07412  texture { txt021 } }

cone {
    <-1.75319, 4.98153, 1.48945>, 0.07412,
    <-1.4655, 4.58555, 0.510547>, 0.07412 open
    texture { txt021 }
}

sphere { <-1.4655, 4.58555, 0.510547>, 0.07412  texture { txt021 } }

cone {
    <-1.4655, 4.58555, 0.510547>, 0.07412,
    <-0.534503, 5.075, 0.208049>, 0.07412 open
    texture { txt021 }
}

sphere { <-0.534503, 5.075, 0.208049>, 0.07412  texture { txt021 } }

#declare txt022 = texture {
    pigment {
        color red 0 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt022

cone {
    <-0.712307, 5.62223, 0.208049>, 0.07412,
    <-1.28769, 6.11168, 1>, 0.07412 open
    texture { txt022 }
}

sphere { <-1.28769, 6.11168, 1>, 0.07412  texture { txt022 } }

cone {
    <-1.28769, 6.11168, 1>, 0.07412,
    <-1.4655, 5.3775, 1.79195>, 0.07412 open
    texture { txt022 }
}

sphere { <-1.4655, 5.3775, 1.79195>, 0.07412  texture { txt022 } }

cone {
    <-1.4655, 5.3775, 1.79195>, 0.07412,
    <-1, 4.4343, 1.48945>, 0.07412 open
    texture { txt022 }
}

sphere { <-1, 4.4343, 1.48945>, 0.07412  texture { txt022 } }

cone {
    <-1, 4.4343, 1.48945>, 0.07412,
    <-0.534503, 4.58555, 0.510547>, 0.07412 open
    texture { txt022 }
}

sphere { <-0.534503, 4.58555, 0.510547>, 0.07412  texture { txt022 } }

cone {
    <-0.534503, 4.58555, 0.510547>, 0.07412,
    <-0.712307, 5.62223, 0.208049>, 0.07412 open
    texture { txt022 }
}

sphere { <-0.712307, 5.62223, 0.208049>, 0.07412  texture { txt022 } }

#declare txt023 = texture {
    pigment {
        color red 0 green 1 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt023

cone {
    <-1.28769, 5.62223, 0.208049>, 0.07412,
    <-1.93099, 5.22625, 1>, 0.07412 open
    texture { txt023 }
}

sphere { <-1.93099, 5.22625, 1>, 0.07412  texture { txt023 } }

cone {
    <-1.93099, 5.22625, 1>, 0.07412,
    <-1.28769, 4.83028, 1.79195>, 0.07412 open
    texture { txt023 }
}

sphere { <-1.28769, 4.83028, 1.79195>, 0.07412  texture { txt023 } }

cone {
    <-1.28769, 4.83028, 1.79195>, 0.07412,
    <-0.246809, 4.98153, 1.48945>, 0.07412 open
    texture { txt023 }
}

sphere { <-0.246809, 4.98153, 1.48945>, 0.07412  texture { txt023 } }

cone {
    <-0.246809, 4.98153, 1.48945>, 0.07412,
    <-0.246809, 5.47098, 0.510547>, 0.07412 open
    texture { txt023 }
}

sphere { <-0.246809, 5.47098, 0.510547>, 0.07412  texture { txt023 } }

cone {
    <-0.246809, 5.47098, 0.510547>, 0.07412,
    <-1.28769, 5.62223, 0.208049>, 0.07412 open
    texture { txt023 }
}

sphere { <-1.28769, 5.62223, 0.208049>, 0.07412  texture { txt023 } }

#declare txt024 = texture {
    pigment {
        color red 1 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt024

cone {
    <-1.4655, 5.075, 0.208049>, 0.07412,
    <-1.28769, 4.34082, 1>, 0.07412 open
    texture { txt024 }
}

sphere { <-1.28769, 4.34082, 1>, 0.07412  texture { txt024 } }

cone {
    <-1.28769, 4.34082, 1>, 0.07412,
    <-0.712307, 4.83028, 1.79195>, 0.07412 open
    texture { txt024 }
}

sphere { <-0.712307, 4.83028, 1.79195>, 0.07412  texture { txt024 } }

cone {
    <-0.712307, 4.83028, 1.79195>, 0.07412,
    <-0.534503, 5.86695, 1.48945>, 0.07412 open
    texture { txt024 }
}

sphere { <-0.534503, 5.86695, 1.48945>, 0.07412  texture { txt024 } }

cone {
    <-0.534503, 5.86695, 1.48945>, 0.07412,
    <-1, 6.0182, 0.510547>, 0.07412 open
    texture { txt024 }
}

sphere { <-1, 6.0182, 0.510547>, 0.07412  texture { txt024 } }

cone {
    <-1, 6.0182, 0.510547>, 0.07412,
    <-1.4655, 5.075, 0.208049>, 0.07412 open
    texture { txt024 }
}

sphere { <-1.4655, 5.075, 0.208049>, 0.07412  texture { txt024 } }

#declare txt025 = texture {
    pigment {
        color red 1 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt025

cone {
    <-1, 4.7368, 0.208049>, 0.07412,
    <-0.246809, 4.67903, 1>, 0.07412 open
    texture { txt025 }
}

sphere { <-0.246809, 4.67903, 1>, 0.07412  texture { txt025 } }

cone {
    <-0.246809, 4.67903, 1>, 0.07412,
    <-0.534503, 5.3775, 1.79195>, 0.07412 open
    texture { txt025 }
}

sphere { <-0.534503, 5.3775, 1.79195>, 0.07412  texture { txt025 } }

cone {
    <-0.534503, 5.3775, 1.79195>, 0.07412,
    <-1.4655, 5.86695, 1.48945>, 0.07412 open
    texture { txt025 }
}

sphere { <-1.4655, 5.86695, 1.48945>, 0.07412  texture { txt025 } }

cone {
    <-1.4655, 5.86695, 1.48945>, 0.07412,
    <-1.75319, 5.47098, 0.510547>, 0.07412 open
    texture { txt025 }
}

sphere { <-1.75319, 5.47098, 0.510547>, 0.07412  texture { txt025 } }

cone {
    <-1.75319, 5.47098, 0.510547>, 0.07412,
    <-1, 4.7368, 0.208049>, 0.07412 open
    texture { txt025 }
}

sphere { <-1, 4.7368, 0.208049>, 0.07412  texture { txt025 } }

#declare txt026 = texture {
    pigment {
        color red 1 green 0 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt026

cone {
    <1.28769, 4.34082, 1>, 0.07412,
    <1.93099, 5.22625, 1>, 0.07412 open
    texture { txt026 }
}

sphere { <1.93099, 5.22625, 1>, 0.07412  texture { txt026 } }

cone {
    <1.93099, 5.22625, 1>, 0.07412,
    <1.28769, 6.11168, 1>, 0.07412 open
    texture { txt026 }
}

sphere { <1.28769, 6.11168, 1>, 0.07412  texture { txt026 } }

cone {
    <1.28769, 6.11168, 1>, 0.07412,
    <0.246809, 5.77348, 1>, 0.07412 open
    texture { txt026 }
}

sphere { <0.246809, 5.77348, 1>, 0.07412  texture { txt026 } }

cone {
    <0.246809, 5.77348, 1>, 0.07412,
    <0.246809, 4.67903, 1>, 0.07412 open
    texture { txt026 }
}

sphere { <0.246809, 4.67903, 1>, 0.07412  texture { txt026 } }

cone {
    <0.246809, 4.67903, 1>, 0.07412,
    <1.28769, 4.34082, 1>, 0.07412 open
    texture { txt026 }
}

sphere { <1.28769, 4.34082, 1>, 0.07412  texture { txt026 } }

#declare txt027 = texture {
    pigment {
        color red 0 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt027

cone {
    <1.4655, 5.075, 0.208049>, 0.07412,
    <1.75319, 5.77348, 1>, 0.07412 open
    texture { txt027 }
}

sphere { <1.75319, 5.77348, 1>, 0.07412  texture { txt027 } }

cone {
    <1.75319, 5.77348, 1>, 0.07412,
    <1, 5.7157, 1.79195>, 0.07412 open
    texture { txt027 }
}

sphere { <1, 5.7157, 1.79195>, 0.07412  texture { txt027 } }

cone {
    <1, 5.7157, 1.79195>, 0.07412,
    <0.246809, 4.98153, 1.48945>, 0.07412 open
    texture { txt027 }
}

sphere { <0.246809, 4.98153, 1.48945>, 0.07412  texture { txt027 } }

cone {
    <0.246809, 4.98153, 1.48945>, 0.07412,
    <0.534503, 4.58555, 0.510547>, 0.07412 open
    texture { txt027 }
}

sphere { <0.534503, 4.58555, 0.510547>, 0.07412  texture { txt027 } }

cone {
    <0.534503, 4.58555, 0.510547>, 0.07412,
    <1.4655, 5.075, 0.208049>, 0.07412 open
    texture { txt027 }
}

sphere { <1.4655, 5.075, 0.208049>, 0.07412  texture { txt027 } }

#declare txt028 = texture {
    pigment {
        color red 0 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt028

cone {
    <1.28769, 5.62223, 0.208049>, 0.07412,
    <0.712307, 6.11168, 1>, 0.07412 open
    texture { txt028 }
}

sphere { <0.712307, 6.11168, 1>, 0.07412  texture { txt028 } }

cone {
    <0.712307, 6.11168, 1>, 0.07412,
    <0.534503, 5.3775, 1.79195>, 0.07412 open
    texture { txt028 }
}

sphere { <0.534503, 5.3775, 1.79195>, 0.07412  texture { txt028 } }

cone {
    <0.534503, 5.3775, 1.79195>, 0.07412,
    <1, 4.4343, 1.48945>, 0.07412 open
    texture { txt028 }
}

sphere { <1, 4.4343, 1.48945>, 0.07412  texture { txt028 } }

cone {
    <1, 4.4343, 1.48945>, 0.07412,
    <1.4655, 4.58555, 0.510547>, 0.07412 open
    texture { txt028 }
}

sphere { <1.4655, 4.58555, 0.510547>, 0.07412  texture { txt028 } }

cone {
    <1.4655, 4.58555, 0.510547>, 0.07412,
    <1.28769, 5.62223, 0.208049>, 0.07412 open
    texture { txt028 }
}

sphere { <1.28769, 5.62223, 0.208049>, 0.07412  texture { txt028 } }

#declare txt029 = texture {
    pigment {
        color red 0 green 1 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt029

cone {
    <0.712307, 5.62223, 0.208049>, 0.07412,
    <0.0690053, 5.22625, 1>, 0.07412 open
    texture { txt029 }
}

sphere { <0.0690053, 5.22625, 1>, 0.07412  texture { txt029 } }

cone {
    <0.0690053, 5.22625, 1>, 0.07412,
    <0.712307, 4.83028, 1.79195>, 0.07412 open
    texture { txt029 }
}

sphere { <0.712307, 4.83028, 1.79195>, 0.07412  texture { txt029 } }

cone {
    <0.712307, 4.83028, 1.79195>, 0.07412,
    <1.75319, 4.98153, 1.48945>, 0.07412 open
    texture { txt029 }
}

sphere { <1.75319, 4.98153, 1.48945>, 0.07412  texture { txt029 } }

cone {
    <1.75319, 4.98153, 1.48945>, 0.07412,
    <1.75319, 5.47098, 0.510547>, 0.07412 open
    texture { txt029 }
}

sphere { <1.75319, 5.47098, 0.510547>, 0.07412  texture { txt029 } }

cone {
    <1.75319, 5.47098, 0.510547>, 0.07412,
    <0.712307, 5.62223, 0.208049>, 0.07412 open
    texture { txt029 }
}

sphere { <0.712307, 5.62223, 0.208049>, 0.07412  texture { txt029 } }

#declare txt030 = texture {
    pigment {
        color red 1 green 0 blue 1
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt030

cone {
    <0.534503, 5.075, 0.208049>, 0.07412,
    <0.712307, 4.34082, 1>, 0.07412 open
    texture { txt030 }
}

sphere { <0.712307, 4.34082, 1>, 0.07412  texture { txt030 } }

cone {
    <0.712307, 4.34082, 1>, 0.07412,
    <1.28769, 4.83028, 1.79195>, 0.07412 open
    texture { txt030 }
}

sphere { <1.28769, 4.83028, 1.79195>, 0.07412  texture { txt030 } }

cone {
    <1.28769, 4.83028, 1.79195>, 0.07412,
    <1.4655, 5.86695, 1.48945>, 0.07412 open
    texture { txt030 }
}

sphere { <1.4655, 5.86695, 1.48945>, 0.07412  texture { txt030 } }

cone {
    <1.4655, 5.86695, 1.48945>, 0.07412,
    <1, 6.0182, 0.510547>, 0.07412 open
    texture { txt030 }
}

sphere { <1, 6.0182, 0.510547>, 0.07412  texture { txt030 } }

cone {
    <1, 6.0182, 0.510547>, 0.07412,
    <0.534503, 5.075, 0.208049>, 0.07412 open
    texture { txt030 }
}

sphere { <0.534503, 5.075, 0.208049>, 0.07412  texture { txt030 } }

#declare txt031 = texture {
    pigment {
        color red 1 green 1 blue 0
    } // pigment
    // normal { bumps, ripples, etc. }
    finish {
        ambient 0
        diffuse 0.5
        phong 0.3  phong_size 3.0827
        reflection 0.2
    } // finish
} // texture txt031

cone {
    <1, 4.7368, 0.208049>, 0.07412,
    <1.75319, 4.67903, 1>, 0.07412 open
    texture { txt031 }
}

sphere { <1.75319, 4.67903, 1>, 0.07412  texture { txt031 } }

cone {
    <1.75319, 4.67903, 1>, 0.07412,
    <1.4655, 5.3775, 1.79195>, 0.07412 open
    texture { txt031 }
}

sphere { <1.4655, 5.3775, 1.79195>, 0.07412  texture { txt031 } }

cone {
    <1.4655, 5.3775, 1.79195>, 0.07412,
    <0.534503, 5.86695, 1.48945>, 0.07412 open
    texture { txt031 }
}

sphere { <0.534503, 5.86695, 1.48945>, 0.07412  texture { txt031 } }

cone {
    <0.534503, 5.86695, 1.48945>, 0.07412,
    <0.246809, 5.47098, 0.510547>, 0.07412 open
    texture { txt031 }
}

sphere { <0.246809, 5.47098, 0.510547>, 0.07412  texture { txt031 } }

cone {
    <0.246809, 5.47098, 0.510547>, 0.07412,
    <1, 4.7368, 0.208049>, 0.07412 open
    texture { txt031 }
}

sphere { <1, 4.7368, 0.208049>, 0.07412  texture { txt031 } }

