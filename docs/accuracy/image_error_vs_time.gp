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
0.261092 1.50511e-07
e
0.293971 0.083748
e
0.25235 1.48716e-05
e
0.264318 1.90672e-07
e
0.259723 1.56066e-07
e
0.255988 7.47616e-07
e
0.306597 0.0849116
e
0.193472 5.88415e-07
e
0.260316 0.000210192
e
0.262903 1.50511e-07
e
0.264186 1.50511e-07
e
0.00752652 1e-07
e
0.00751791 0.00149922
e
0.00757824 1e-07
e
0.00755737 1e-07
e
0.00754757 1e-07
e
0.00755879 1e-07
e
0.00770684 1e-07
e
0.00755807 1e-07
e
0.00753587 0.000974903
e
0.00757459 3.15413e-06
e
0.00748772 1e-07
e
0.00801207 1e-07
e
0.00799738 0.0254205
e
0.00796652 1e-07
e
0.00796716 1e-07
e
0.00799453 1e-07
e
0.00799417 1e-07
e
0.00799196 1e-07
e
0.00802148 1e-07
e
0.00800888 0.0253143
e
0.00800897 1e-07
e
0.00803811 1.08997e-07
e
0.00512111 6.25825e-05
e
0.00675197 0.128897
e
0.00290762 0.0246184
e
0.00680446 6.25931e-05
e
0.00680762 6.25825e-05
e
0.00687739 6.55451e-05
e
0.00680055 0.0303038
e
0.00682649 6.49424e-05
e
0.0067507 0.133782
e
0.00682385 6.25825e-05
e
0.00681347 6.25825e-05
e
