// scenes/pov/w1-sphere-grid.pov — W1 of docs/workloads.md in POV-Ray 3.7: 1024 spheres, sphere
// 32 i + j at (i - 15.5, 0, j - 15.5), radius 0.4, one point light, Phong and shadows; the scene of
// scenes/bench/w1-sphere-grid.json (render: povray +W1920 +H1080 -A w1-sphere-grid.pov).
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light 0.1 max_trace_level 6 }
camera { location <0, 12, -22> look_at <0, 0, 0> right x*1920/1080 angle 72.734351 }  // vertical 45 degrees
background { color rgb <0.05, 0.05, 0.08> }
light_source { <10, 20, -10> color rgb 1 }
#declare Grey = texture { pigment { color rgb 0.8 } finish { ambient 0.2 diffuse 0.8 phong 0.3 phong_size 40 } }
#declare I = 0;
#while (I < 32)
  #declare J = 0;
  #while (J < 32)
    sphere { <I - 15.5, 0, J - 15.5>, 0.4 texture { Grey } }
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
