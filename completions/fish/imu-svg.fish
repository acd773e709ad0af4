complete -c imu-svg -l plot -d 'What to draw' -r -f -a "xy\t'Trajectory in the horizontal plane (px, py)'
xz\t'Trajectory in the x–z plane (px, pz)'
yz\t'Trajectory in the y–z plane (py, pz)'
time\t'Columns against t'
attitude\t'Roll, pitch and yaw (degrees) of `t,qw,qx,qy,qz` against t, one panel each, the `--overlay` table\'s (the truth) drawn in the same panels'
hist\t'`imu-noise hist` output: bars and the fitted normal'
acf\t'`imu-noise acf` output, with the ±1.96/√N band'
psd\t'`imu-noise psd` output, log–log'
allan\t'`imu-noise allan` output, log–log, with bounds and fitted lines when present'
loglog\t'Any table, log–log: the first column against the others (or --columns), e.g. `imu-design --sweep n`'"
complete -c imu-svg -l columns -d 'Columns to draw (time: default the ax … gz present; hist/acf/psd/allan: default all)' -r
complete -c imu-svg -l shade -d 'Shade the rows where this 0/1 column is 1 (time), e.g. `still`' -r
complete -c imu-svg -l events -d 'Draw these events over the signals (time): imu-detect --events output or any `kind,start,end` list; spans shaded by kind, taps as lines (still and moving segments are left to --shade)' -r -F
complete -c imu-svg -l label -d 'Legend label of each input, in order (default: the file name)' -r
complete -c imu-svg -l overlay -d 'A reference drawn with the others (e.g. imu-sim --truth): a trajectory (xy, xz, yz) or an attitude with t,qw..qz (attitude)' -r -F
complete -c imu-svg -l ylabel -d 'Label of the vertical axis (loglog)' -r
complete -c imu-svg -l title -d 'Title' -r
complete -c imu-svg -l width -d 'Width, px' -r
complete -c imu-svg -l height -d 'Height, px' -r
complete -c imu-svg -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-svg -l stack -d 'One panel per column (time)'
complete -c imu-svg -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-svg -s V -l version -d 'Print version'
