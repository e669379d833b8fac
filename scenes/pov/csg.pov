// scenes/pov/csg.pov — a rounded cube with three holes (the intersection of a box and a sphere minus three cylinders): the scene of csg.json in POV-Ray 3.7
// (render: povray +W640 +H480 -A csg.pov).
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light 1 max_trace_level 6 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> right x*640/480 angle 57.822402 }  // vertical 45 degrees
background { color rgb <0.05, 0.06, 0.1> }
light_source { <5, 8, -6> color rgb 1 }
#declare Floor = texture { pigment { color rgb <0.6, 0.6, 0.55> } finish { ambient 0.1 diffuse 0.7 } }
#declare Shape = texture { pigment { color rgb <0.8, 0.3, 0.2> } finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 40 } }
plane { y, 0 texture { Floor } }
difference {
  intersection { box { -1, 1 } sphere { 0, 1.35 } }
  cylinder { <0, -2, 0>, <0, 2, 0>, 0.55 }
  cylinder { <0, 0, -2>, <0, 0, 2>, 0.55 }
  cylinder { <-2, 0, 0>, <2, 0, 0>, 0.55 }
  texture { Shape } rotate y*30 translate <0, 1, 0>
}
