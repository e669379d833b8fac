set terminal pngcairo size 1200,760 font ',10' noenhanced
set output 'image_error_vs_time.png'
set logscale xy
set grid
set key outside right top font ',9' spacing 1.0
set yrange [5e-08:*]
set title 'Images: error against time, one point per scene and mode'
set xlabel 'seconds per frame (1 thread)'
set ylabel 'RMSE against the robust render (floor 1e-7 = identical)'
plot '-' using 1:2 with points pt 1 ps 1.6 title "showcase.json: default", '-' using 1:2 with points pt 2 ps 1.6 title "showcase.json: fast", '-' using 1:2 with points pt 3 ps 1.6 title "showcase.json: default,sphere=textbook", '-' using 1:2 with points pt 4 ps 1.6 title "showcase.json: default,sphere=stable", '-' using 1:2 with points pt 5 ps 1.6 title "showcase.json: default,triangle=moller_trumbore", '-' using 1:2 with points pt 6 ps 1.6 title "showcase.json: default,division=newton", '-' using 1:2 with points pt 7 ps 1.6 title "showcase.json: default,division=estimate", '-' using 1:2 with points pt 8 ps 1.6 title "showcase.json: default,offset=fixed", '-' using 1:2 with points pt 9 ps 1.6 title "showcase.json: default,quadric=textbook", '-' using 1:2 with points pt 10 ps 1.6 title "showcase.json: default,torus=ferrari", '-' using 1:2 with points pt 11 ps 1.6 title "quadrics.json: default", '-' using 1:2 with points pt 12 ps 1.6 title "quadrics.json: fast", '-' using 1:2 with points pt 13 ps 1.6 title "quadrics.json: default,sphere=textbook", '-' using 1:2 with points pt 14 ps 1.6 title "quadrics.json: default,sphere=stable", '-' using 1:2 with points pt 1 ps 1.6 title "quadrics.json: default,triangle=moller_trumbore", '-' using 1:2 with points pt 2 ps 1.6 title "quadrics.json: default,division=newton", '-' using 1:2 with points pt 3 ps 1.6 title "quadrics.json: default,division=estimate", '-' using 1:2 with points pt 4 ps 1.6 title "quadrics.json: default,offset=fixed", '-' using 1:2 with points pt 5 ps 1.6 title "quadrics.json: default,quadric=textbook", '-' using 1:2 with points pt 6 ps 1.6 title "quadrics.json: default,torus=ferrari", '-' using 1:2 with points pt 7 ps 1.6 title "tori.json: default", '-' using 1:2 with points pt 8 ps 1.6 title "tori.json: fast", '-' using 1:2 with points pt 9 ps 1.6 title "tori.json: default,sphere=textbook", '-' using 1:2 with points pt 10 ps 1.6 title "tori.json: default,sphere=stable", '-' using 1:2 with points pt 11 ps 1.6 title "tori.json: default,triangle=moller_trumbore", '-' using 1:2 with points pt 12 ps 1.6 title "tori.json: default,division=newton", '-' using 1:2 with points pt 13 ps 1.6 title "tori.json: default,division=estimate", '-' using 1:2 with points pt 14 ps 1.6 title "tori.json: default,offset=fixed", '-' using 1:2 with points pt 1 ps 1.6 title "tori.json: default,quadric=textbook", '-' using 1:2 with points pt 2 ps 1.6 title "tori.json: default,torus=ferrari", '-' using 1:2 with points pt 3 ps 1.6 title "far-and-grazing.json: default", '-' using 1:2 with points pt 4 ps 1.6 title "far-and-grazing.json: fast", '-' using 1:2 with points pt 5 ps 1.6 title "far-and-grazing.json: default,sphere=textbook", '-' using 1:2 with points pt 6 ps 1.6 title "far-and-grazing.json: default,sphere=stable", '-' using 1:2 with points pt 7 ps 1.6 title "far-and-grazing.json: default,triangle=moller_trumbore", '-' using 1:2 with points pt 8 ps 1.6 title "far-and-grazing.json: default,division=newton", '-' using 1:2 with points pt 9 ps 1.6 title "far-and-grazing.json: default,division=estimate", '-' using 1:2 with points pt 10 ps 1.6 title "far-and-grazing.json: default,offset=fixed", '-' using 1:2 with points pt 11 ps 1.6 title "far-and-grazing.json: default,quadric=textbook", '-' using 1:2 with points pt 12 ps 1.6 title "far-and-grazing.json: default,torus=ferrari"
0.192405 1.50511e-07
e
0.226195 0.083748
e
0.192126 1.48716e-05
e
0.192462 1.90672e-07
e
0.192923 1.56066e-07
e
0.193081 7.47616e-07
e
0.319735 0.0849116
e
0.137966 0.000210192
e
0.12739 1.50511e-07
e
0.126733 1.50511e-07
e
0.00752754 1e-07
e
0.00356645 0.00149922
e
0.00353735 1e-07
e
0.00352996 1e-07
e
0.0035986 1e-07
e
0.00354275 1e-07
e
0.00403787 1e-07
e
0.00354432 0.000974903
e
0.00363416 3.15413e-06
e
0.00358457 1e-07
e
0.00802751 1e-07
e
0.0047844 0.0254205
e
0.00681408 1e-07
e
0.00787177 1e-07
e
0.00796868 1e-07
e
0.00796693 1e-07
e
0.0074663 1e-07
e
0.00798826 0.0253143
e
0.00795858 1e-07
e
0.00792807 1.08997e-07
e
0.00282708 6.25825e-05
e
0.00282333 0.128897
e
0.00283274 0.0246184
e
0.00302768 6.25931e-05
e
0.00285032 6.25825e-05
e
0.00297197 6.55451e-05
e
0.00287495 0.0303038
e
0.00278502 0.133782
e
0.00549172 6.25825e-05
e
0.00292807 6.25825e-05
e
