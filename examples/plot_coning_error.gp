# SPDX-License-Identifier: MIT
# Attitude error per integration method on the coning benchmark (CSV of examples/time_integration).
#   gnuplot -e "csv='coning.csv'; png='docs/coning_error.png'" examples/plot_coning_error.gp
if (!exists("csv")) csv = 'coning.csv'
if (!exists("png")) png = 'coning_error.png'
set datafile separator ','
set terminal pngcairo size 900,540 noenhanced font ',11'
set output png
set title 'Coning 10 deg at 1 Hz, body rates sampled at 100 Hz: attitude error'
set xlabel 'time [s]'
set ylabel 'attitude error [rad]'
set logscale y
set format y '%.0e'
set grid
set key outside right
plot csv using 1:2 skip 2 with lines lw 2 title 'ZOH (eq. 45)', \
     csv using 1:3 skip 2 with lines lw 2 title 'trapezoid', \
     csv using 1:4 skip 2 with lines lw 2 title 'coning-corrected', \
     csv using 1:5 skip 2 with lines lw 2 title 'Magnus-4'
