set terminal pngcairo size 1400,1100 font ',10' noenhanced
set output 'image_error_vs_time.png'
set multiplot layout 2,2 title 'Images: error against time, one point per accuracy mode or knob change (red: the default)' font ',13'
set logscale xy
set grid
unset key
set format y '%.0e'
set xtics (1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 1e-1, 2e-1, 5e-1, 1e0, 2e0, 5e0, 1e1, 2e1, 5e1, 1e2, 2e2, 5e2, 1e3, 2e3, 5e3, 1e4, 2e4, 5e4)
set format x '%g'
set xlabel 'seconds per frame (1 thread)'
set ylabel 'RMSE against the robust render'
set yrange [1e-12:1]
set ytics ('1e-09' 1e-09, '1e-08' 1e-08, '1e-07' 1e-07, '1e-06' 1e-06, '1e-05' 1e-05, '1e-04' 1e-04, '1e-03' 1e-03, '1e-02' 1e-02, '1e-01' 1e-01, '1e+00' 1e+00, 'exact (0)' 3.33333e-11)
set arrow 1 from graph 0, first 1e-09 to graph 1, first 1e-09 nohead dt 2 lc rgb 'gray40'
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ interfaces=nearest" at first 0.108778, first 1.53858e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.110692, first 0.000263231 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ triangle=moller_trumbore" at first 0.112457, first 1.59295e-07 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 5 "fast" at first 0.115131, first 0.0690737 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=textbook" at first 0.11528, first 1.48619e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "default" at first 0.115641, first 1.53858e-07 right offset -0.8,1 font ',8' tc rgb '#b01010'
set label 8 "+ sphere=stable" at first 0.119247, first 1.93053e-07 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 9 "+ division=reciprocal" at first 0.122315, first 5.89503e-07 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ quadric=textbook" at first 0.125326, first 7.38501e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ division=newton" at first 0.125885, first 5.89375e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.132382, first 1.54041e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ division=estimate" at first 0.147053, first 0.0465677 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0836757:0.435114]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.108778 1.53858e-07
0.110692 0.000263231
0.112457 1.59295e-07
0.115131 0.0690737
0.11528 1.48619e-05
0.119247 1.93053e-07
0.122315 5.89503e-07
0.125326 7.38501e-07
0.125885 5.89375e-07
0.132382 1.54041e-07
0.147053 0.0465677
e
0.115641 1.53858e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ torus=ferrari" at first 0.00175253, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ sphere=stable" at first 0.00176258, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ interfaces=nearest" at first 0.00178136, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=textbook" at first 0.0018284, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ quadric=textbook" at first 0.00183251, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ offset=fixed" at first 0.00249467, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 8 "+ division=estimate" at first 0.00257183, first 1.32702e-10 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ division=reciprocal" at first 0.00258799, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ triangle=moller_trumbore" at first 0.00260274, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ division=newton" at first 0.00261668, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.0026916, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "default" at first 0.00271531, first 5.28298e-11 left offset 0.8,2 font ',8' tc rgb '#b01010'
set title 'quadrics.json' font ',12'
set xrange [0.0013481:0.00701014]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00175253 3.33333e-12
0.00176258 8.37295e-12
0.00178136 2.10319e-11
0.0018284 5.28298e-11
0.00183251 3.27192e-06
0.00249467 0.00121314
0.00257183 1.32702e-10
0.00258799 3.33333e-12
0.00260274 8.37295e-12
0.00261668 2.10319e-11
0.0026916 0.00197102
e
0.00271531 5.28298e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ division=estimate" at first 0.00173605, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ quadric=textbook" at first 0.00173924, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ interfaces=nearest" at first 0.00175281, first 2.10319e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=textbook" at first 0.00181154, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=stable" at first 0.00181526, first 1.32702e-10 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 7 "default" at first 0.0018304, first 3.33333e-12 left offset 0.8,3 font ',8' tc rgb '#b01010'
set label 8 "+ torus=ferrari" at first 0.00185683, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ division=newton" at first 0.00185921, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ triangle=moller_trumbore" at first 0.0018787, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.0018797, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=reciprocal" at first 0.00217268, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ offset=fixed" at first 0.00218502, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00133542:0.0069442]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00173605 3.33333e-12
0.00173924 8.37295e-12
0.00175281 2.10319e-11
0.00181154 5.28298e-11
0.00181526 1.32702e-10
0.00185683 7.78221e-08
0.00185921 8.37295e-12
0.0018787 2.10319e-11
0.0018797 0.0255463
0.00217268 5.28298e-11
0.00218502 0.0255463
e
0.0018304 3.33333e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00139171, first 0.133782 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "fast" at first 0.00140138, first 0.139827 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "+ division=reciprocal" at first 0.00140811, first 6.49424e-05 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "+ interfaces=nearest" at first 0.00141324, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ division=estimate" at first 0.00141679, first 0.00791349 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ quadric=textbook" at first 0.00142732, first 6.25825e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=textbook" at first 0.00142794, first 0.025402 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 9 "+ division=newton" at first 0.00143285, first 6.49424e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 10 "+ triangle=moller_trumbore" at first 0.00144365, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ torus=ferrari" at first 0.00145853, first 6.25825e-05 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 12 "default" at first 0.00145894, first 6.25825e-05 right offset -0.8,1 font ',8' tc rgb '#b01010'
set label 13 "+ sphere=stable" at first 0.00150248, first 6.25931e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.00107054:0.00556682]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00139171 0.133782
0.00140138 0.139827
0.00140811 6.49424e-05
0.00141324 6.25825e-05
0.00141679 0.00791349
0.00142732 6.25825e-05
0.00142794 0.025402
0.00143285 6.49424e-05
0.00144365 6.25825e-05
0.00145853 6.25825e-05
0.00150248 6.25931e-05
e
0.00145894 6.25825e-05
e
unset multiplot
