# Re-draw with: gnuplot series.gp (in this folder)
set datafile separator comma
set datafile columnheaders
set title 'Series in the comparison window' noenhanced
set xlabel 't [s]' noenhanced
set ylabel '[m/s]' noenhanced
set grid
set key outside right top noenhanced
set terminal svg size 800,420 dynamic font 'sans,12' background '#ffffff'
set output 'series.svg'
plot 'series.csv' using 1:2 with lines lw 1.5 title 'data/flume2d/recorded/waveC_dp0.005/stokes2.csv:u', \
     '' using 3:4 with lines lw 1.5 title 'data/flume2d/recorded/waveC_dp0.005/probes.csv:u(x=1.035 z=-0.05)'
set terminal pngcairo size 800,420 font 'sans,10' background '#ffffff'
set output 'series.png'
replot
unset output
