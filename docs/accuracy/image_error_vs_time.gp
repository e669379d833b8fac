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
0.360569 1.50511e-07
e
0.306181 0.0837473
e
0.26983 1.48719e-05
e
0.291192 1.90672e-07
e
0.27378 1.56066e-07
e
0.273138 7.47616e-07
e
0.432292 0.0849115
e
0.277165 5.88415e-07
e
0.266307 0.000210192
e
0.26744 1.50511e-07
e
0.253958 1.50511e-07
e
0.00365358 1e-07
e
0.00359348 0.00197102
e
0.00400663 1e-07
e
0.00676571 1e-07
e
0.0035816 1e-07
e
0.00755835 1e-07
e
0.00705979 1e-07
e
0.00758434 1e-07
e
0.00752297 0.00121314
e
0.00766551 3.27192e-06
e
0.00779502 1e-07
e
0.00809768 1e-07
e
0.00819332 0.0255575
e
0.00813226 1e-07
e
0.00816033 1e-07
e
0.00806661 1e-07
e
0.00821314 1e-07
e
0.00844576 1e-07
e
0.00823049 1e-07
e
0.00819046 0.0255169
e
0.00888221 1e-07
e
0.00816169 1.03511e-07
e
0.00688647 6.25825e-05
e
0.00603091 0.128897
e
0.0068284 0.0246184
e
0.00688668 6.25931e-05
e
0.00638587 6.25825e-05
e
0.00516935 6.55451e-05
e
0.00687244 0.0303038
e
0.0068736 6.49424e-05
e
0.00688845 0.133782
e
0.00499407 6.25825e-05
e
0.00687036 6.25825e-05
e
