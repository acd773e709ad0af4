complete -c imu-fuse -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-fuse -l geometry -d 'The array: grid4x4x2, tetra, cube, line:N, point:N, or an imukit.array.v1 file' -r
complete -c imu-fuse -l spacing -d 'Pitch (grid, line) or edge (tetra, cube) of a preset, m' -r
complete -c imu-fuse -l subset -d 'Use only these sensors (indices into the array, comma separated)' -r
complete -c imu-fuse -l origin -d 'Body origin: `centroid` (of the sensors used) or x,y,z in m' -r
complete -c imu-fuse -l sigma-a -d 'Accelerometer white-noise σ per sample, m/s²' -r
complete -c imu-fuse -l sigma-g -d 'Gyroscope white-noise σ per sample, rad/s' -r
complete -c imu-fuse -l noise -d 'A noise report (imukit.noise.v1) giving σ per column (white density × √rate)' -r -F
complete -c imu-fuse -l full-scale-a -d 'Accelerometer full scale, m/s²: a sensor reading this much is dropped' -r
complete -c imu-fuse -l full-scale-g -d 'Gyroscope full scale, rad/s' -r
complete -c imu-fuse -l init-rest -d 'Initial rest, s, whose scatter gives each sensor\'s σ (default: found in the data)' -r
complete -c imu-fuse -l precision -d 'Write floats with this many decimals' -r
complete -c imu-fuse -l sd -d 'Add the Cramér–Rao σ of every output column (`ax_sd` …)'
complete -c imu-fuse -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-fuse -s V -l version -d 'Print version'
