// scenes/pov/glass-deep.pov — five stacks of touching glass shapes, seven lights, max_trace_level 16:
// the scene of glass-deep.json in POV-Ray 3.7 (render: povray +W640 +H480 -A glass-deep.pov).
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light 1 max_trace_level 16 adc_bailout 1/255 }
camera { location <0, 4.2, -11> look_at <0, 1.3, 0> right x*640/480 angle 49.320040 }  // vertical 38 degrees
background { color rgb <0.08, 0.09, 0.12> }
light_source { <-8, 9, -8> color rgb 0.22 }
light_source { <8, 9, -8> color rgb 0.22 }
light_source { <0, 10, -10> color rgb 0.22 }
light_source { <-6, 6, 4> color rgb 0.22 }
light_source { <6, 6, 4> color rgb 0.22 }
light_source { <0, 12, 0> color rgb 0.22 }
light_source { <-3, 4, -9> color rgb 0.22 }
plane { y, 0 pigment { color rgb <0.75, 0.72, 0.66> } finish { ambient 0.04 diffuse 0.6 } }
#macro Glass(Ior)
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.6 phong_size 120 reflection 0.08 }
  interior { ior Ior }
#end
box { <-5.1, 0, -0.7>, <-3.7, 1, 0.7> Glass(1.0003) }
cylinder { <-4.4, 1, 0>, <-4.4, 2, 0>, 0.5 Glass(1.5) }
sphere { <-4.4, 2.5, 0>, 0.5 Glass(2.47) }
box { <-2.9, 0, -0.7>, <-1.5, 1, 0.7> Glass(1.33) }
cylinder { <-2.2, 1, 0>, <-2.2, 2, 0>, 0.5 Glass(1.9) }
sphere { <-2.2, 2.5, 0>, 0.5 Glass(1.0003) }
box { <-0.7, 0, -0.7>, <0.7, 1, 0.7> Glass(1.5) }
cylinder { <0, 1, 0>, <0, 2, 0>, 0.5 Glass(2.47) }
sphere { <0, 2.5, 0>, 0.5 Glass(1.33) }
box { <1.5, 0, -0.7>, <2.9, 1, 0.7> Glass(1.9) }
cylinder { <2.2, 1, 0>, <2.2, 2, 0>, 0.5 Glass(1.0003) }
sphere { <2.2, 2.5, 0>, 0.5 Glass(1.5) }
box { <3.7, 0, -0.7>, <5.1, 1, 0.7> Glass(2.47) }
cylinder { <4.4, 1, 0>, <4.4, 2, 0>, 0.5 Glass(1.33) }
sphere { <4.4, 2.5, 0>, 0.5 Glass(1.9) }
