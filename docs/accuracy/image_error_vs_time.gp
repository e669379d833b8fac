set terminal pngcairo size 1200,760 font ',10' noenhanced
set output 'image_error_vs_time.png'
set logscale xy
set grid
set key outside right top font ',9' spacing 1.0
set yrange [5e-08:*]
set title 'Images: error against time, one point per scene and mode'
set xlabel 'seconds per frame (1 thread)'
set ylabel 'RMSE against the robust render (floor 1e-7 = identical)'
plot '-' using 1:2 with points pt 1 ps 1.6 title "showcase.json: default", '-' using 1:2 with points pt 2 ps 1.6 title "showcase.json: fast", '-' using 1:2 with points pt 3 ps 1.6 title "showcase.json: default,sphere=textbook", '-' using 1:2 with points pt 4 ps 1.6 title "showcase.json: default,sphere=stable", '-' using 1:2 with points pt 5 ps 1.6 title "showcase.json: default,triangle=moller_trumbore", '-' using 1:2 with points pt 6 ps 1.6 title "showcase.json: default,division=newton", '-' using 1:2 with points pt 7 ps 1.6 title "showcase.json: default,division=estimate", '-' using 1:2 with points pt 8 ps 1.6 title "showcase.json: default,offset=fixed", '-' using 1:2 with points pt 9 ps 1.6 title "far-and-grazing.json: default", '-' using 1:2 with points pt 10 ps 1.6 title "far-and-grazing.json: fast", '-' using 1:2 with points pt 11 ps 1.6 title "far-and-grazing.json: default,sphere=textbook", '-' using 1:2 with points pt 12 ps 1.6 title "far-and-grazing.json: default,sphere=stable", '-' using 1:2 with points pt 13 ps 1.6 title "far-and-grazing.json: default,triangle=moller_trumbore", '-' using 1:2 with points pt 14 ps 1.6 title "far-and-grazing.json: default,division=newton", '-' using 1:2 with points pt 1 ps 1.6 title "far-and-grazing.json: default,division=estimate", '-' using 1:2 with points pt 2 ps 1.6 title "far-and-grazing.json: default,offset=fixed"
0.340353 1.50511e-07
e
0.375973 0.0837473
e
0.334099 1.48716e-05
e
0.322243 1.90672e-07
e
0.32096 1.56066e-07
e
0.323155 7.47616e-07
e
0.514835 0.0849115
e
0.320398 0.000210192
e
0.00711473 6.25825e-05
e
0.00704685 0.128985
e
0.00699871 0.024664
e
0.00712104 6.25931e-05
e
0.0070754 6.25825e-05
e
0.00712092 6.55451e-05
e
0.00708025 0.0303038
e
0.00708507 0.133782
e
