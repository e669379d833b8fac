set terminal pngcairo size 1200,760 font ',10' noenhanced
set output 'image_error_vs_time.png'
set logscale xy
set grid
set key outside right top font ',9' spacing 1.0
set yrange [5e-08:*]
set title 'Images: error against time, one point per scene and mode'
set xlabel 'seconds per frame (1 thread)'
set ylabel 'RMSE against the robust render (floor 1e-7 = identical)'
plot '-' using 1:2 with points pt 1 ps 1.6 title "showcase.json: default", '-' using 1:2 with points pt 2 ps 1.6 title "showcase.json: fast", '-' using 1:2 with points pt 3 ps 1.6 title "showcase.json: default,sphere=textbook", '-' using 1:2 with points pt 4 ps 1.6 title "showcase.json: default,sphere=stable", '-' using 1:2 with points pt 5 ps 1.6 title "showcase.json: default,triangle=moller_trumbore", '-' using 1:2 with points pt 6 ps 1.6 title "showcase.json: default,division=newton", '-' using 1:2 with points pt 7 ps 1.6 title "showcase.json: default,division=estimate", '-' using 1:2 with points pt 8 ps 1.6 title "showcase.json: default,division=reciprocal", '-' using 1:2 with points pt 9 ps 1.6 title "showcase.json: default,offset=fixed", '-' using 1:2 with points pt 10 ps 1.6 title "showcase.json: default,quadric=textbook", '-' using 1:2 with points pt 11 ps 1.6 title "showcase.json: default,torus=ferrari", '-' using 1:2 with points pt 12 ps 1.6 title "quadrics.json: default", '-' using 1:2 with points pt 13 ps 1.6 title "quadrics.json: fast", '-' using 1:2 with points pt 14 ps 1.6 title "quadrics.json: default,sphere=textbook", '-' using 1:2 with points pt 1 ps 1.6 title "quadrics.json: default,sphere=stable", '-' using 1:2 with points pt 2 ps 1.6 title "quadrics.json: default,triangle=moller_trumbore", '-' using 1:2 with points pt 3 ps 1.6 title "quadrics.json: default,division=newton", '-' using 1:2 with points pt 4 ps 1.6 title "quadrics.json: default,division=estimate", '-' using 1:2 with points pt 5 ps 1.6 title "quadrics.json: default,division=reciprocal", '-' using 1:2 with points pt 6 ps 1.6 title "quadrics.json: default,offset=fixed", '-' using 1:2 with points pt 7 ps 1.6 title "quadrics.json: default,quadric=textbook", '-' using 1:2 with points pt 8 ps 1.6 title "quadrics.json: default,torus=ferrari", '-' using 1:2 with points pt 9 ps 1.6 title "tori.json: default", '-' using 1:2 with points pt 10 ps 1.6 title "tori.json: fast", '-' using 1:2 with points pt 11 ps 1.6 title "tori.json: default,sphere=textbook", '-' using 1:2 with points pt 12 ps 1.6 title "tori.json: default,sphere=stable", '-' using 1:2 with points pt 13 ps 1.6 title "tori.json: default,triangle=moller_trumbore", '-' using 1:2 with points pt 14 ps 1.6 title "tori.json: default,division=newton", '-' using 1:2 with points pt 1 ps 1.6 title "tori.json: default,division=estimate", '-' using 1:2 with points pt 2 ps 1.6 title "tori.json: default,division=reciprocal", '-' using 1:2 with points pt 3 ps 1.6 title "tori.json: default,offset=fixed", '-' using 1:2 with points pt 4 ps 1.6 title "tori.json: default,quadric=textbook", '-' using 1:2 with points pt 5 ps 1.6 title "tori.json: default,torus=ferrari", '-' using 1:2 with points pt 6 ps 1.6 title "far-and-grazing.json: default", '-' using 1:2 with points pt 7 ps 1.6 title "far-and-grazing.json: fast", '-' using 1:2 with points pt 8 ps 1.6 title "far-and-grazing.json: default,sphere=textbook", '-' using 1:2 with points pt 9 ps 1.6 title "far-and-grazing.json: default,sphere=stable", '-' using 1:2 with points pt 10 ps 1.6 title "far-and-grazing.json: default,triangle=moller_trumbore", '-' using 1:2 with points pt 11 ps 1.6 title "far-and-grazing.json: default,division=newton", '-' using 1:2 with points pt 12 ps 1.6 title "far-and-grazing.json: default,division=estimate", '-' using 1:2 with points pt 13 ps 1.6 title "far-and-grazing.json: default,division=reciprocal", '-' using 1:2 with points pt 14 ps 1.6 title "far-and-grazing.json: default,offset=fixed", '-' using 1:2 with points pt 1 ps 1.6 title "far-and-grazing.json: default,quadric=textbook", '-' using 1:2 with points pt 2 ps 1.6 title "far-and-grazing.json: default,torus=ferrari"
0.120311 1.50825e-07
e
0.143154 0.083769
e
0.119903 1.48724e-05
e
0.122969 1.90956e-07
e
0.122212 1.56368e-07
e
0.122607 7.48196e-07
e
0.198527 0.0849007
e
0.125325 5.89182e-07
e
0.12081 0.000317243
e
0.123676 7.37874e-07
e
0.124468 1.51028e-07
e
0.00281637 1e-07
e
0.00286102 0.00197102
e
0.00282465 1e-07
e
0.0028193 1e-07
e
0.00287686 1e-07
e
0.00282344 1e-07
e
0.00283291 1e-07
e
0.00281489 1e-07
e
0.00281772 0.00121314
e
0.00287135 3.27192e-06
e
0.00281707 1e-07
e
0.0030402 1e-07
e
0.00335043 0.0254585
e
0.00304061 1e-07
e
0.00302014 1e-07
e
0.00303156 1e-07
e
0.00299161 1e-07
e
0.00299545 1e-07
e
0.00298241 1e-07
e
0.00302195 0.0255463
e
0.00302816 1e-07
e
0.00333384 1e-07
e
0.00221127 6.25825e-05
e
0.0021707 0.128897
e
0.00219456 0.0246184
e
0.00220657 6.25931e-05
e
0.00221639 6.25825e-05
e
0.00222839 6.55451e-05
e
0.00221887 0.0303038
e
0.00220338 6.49424e-05
e
0.0021524 0.133782
e
0.00221522 6.25825e-05
e
0.00219602 6.25825e-05
e
