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
0.121709 1.50825e-07
e
0.141878 0.083769
e
0.119525 1.48724e-05
e
0.121791 1.90956e-07
e
0.119952 1.56368e-07
e
0.122291 7.48196e-07
e
0.196706 0.0849007
e
0.123076 5.89182e-07
e
0.120648 0.000317243
e
0.122232 7.37874e-07
e
0.123994 1.51012e-07
e
0.00270306 1e-07
e
0.00275376 0.00197102
e
0.00277443 1e-07
e
0.00279928 1e-07
e
0.00276617 1e-07
e
0.00278323 1e-07
e
0.00275534 1e-07
e
0.00276485 1e-07
e
0.0027342 0.00121314
e
0.00278369 3.27192e-06
e
0.00271815 1e-07
e
0.00274916 1e-07
e
0.00372457 0.0255463
e
0.0035689 1e-07
e
0.00359358 1e-07
e
0.0036817 1e-07
e
0.00369074 1e-07
e
0.00360992 1e-07
e
0.0035559 1e-07
e
0.00357961 0.0255463
e
0.00358497 1e-07
e
0.00379321 1e-07
e
0.00288382 6.25825e-05
e
0.00277895 0.128897
e
0.00286352 0.0246184
e
0.00284243 6.25931e-05
e
0.00287914 6.25825e-05
e
0.00286106 6.55451e-05
e
0.00289118 0.0303038
e
0.00292767 6.49424e-05
e
0.00286764 0.133782
e
0.00291543 6.25825e-05
e
0.00295068 6.25825e-05
e
