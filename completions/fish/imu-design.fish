complete -c imu-design -l horizon -d 'Horizon of free inertial navigation, s' -r
complete -c imu-design -l target-pos -d 'Target σ of the horizontal position error, m' -r
complete -c imu-design -l target-att -d 'Target σ of the tilt error, degrees' -r
complete -c imu-design -l zupt-every -d 'Zero-velocity updates every S seconds: the horizon becomes min(T, S)' -r
complete -c imu-design -s n -l n -d 'Array size to show beside one sensor (default: the smallest meeting the target)' -r
complete -c imu-design -l na -d 'Accelerometer white noise, m/s²/√Hz' -r
complete -c imu-design -l ng -d 'Gyroscope white noise, rad/s/√Hz' -r
complete -c imu-design -l ka -d 'Accelerometer rate random walk, m/s³/√Hz' -r
complete -c imu-design -l kg -d 'Gyroscope rate random walk, rad/s²/√Hz' -r
complete -c imu-design -l ba -d 'Residual accelerometer bias after calibration (σ), m/s²' -r
complete -c imu-design -l bg -d 'Residual gyroscope bias after calibration (σ), rad/s' -r
complete -c imu-design -l noise -d 'An imu-noise report (imukit.noise.v1): white densities and rate random walks' -r -F
complete -c imu-design -l geometry -d 'The array: grid4x4x2, tetra, cube, line:N, point:N, or an imukit.array.v1 file' -r
complete -c imu-design -l spacing -d 'Pitch (grid, line) or edge (tetra, cube) of a preset, m' -r
complete -c imu-design -l subset -d 'Use only these sensors (indices into the array, comma separated)' -r
complete -c imu-design -l origin -d 'Body origin: `centroid` (of the sensors used) or x,y,z in m' -r
complete -c imu-design -l omega -d 'Angular rate for the bound, rad/s: x,y,z or a magnitude about z' -r
complete -c imu-design -l rate -d 'Sampling rate, Hz (σ per sample for the bound and the Monte Carlo)' -r
complete -c imu-design -l mc -d 'Monte Carlo runs checking the prediction' -r
complete -c imu-design -l seed -d 'Seed of the Monte Carlo' -r
complete -c imu-design -l sweep -d 'Write a table (CSV) over N or the horizon instead of the report' -r -f -a "n\t'N from 1 to 1000 (log spaced): columns n, total and every term'
horizon\t'The horizon from 0.1 s to --horizon (log spaced), for N = --n'"
complete -c imu-design -l g -d 'Gravity, m/s²' -r
complete -c imu-design -l shared-bias -d 'The residual biases are common to all sensors (they do not average)'
complete -c imu-design -l json -d 'Write the report as JSON (imukit.design.v1)'
complete -c imu-design -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-design -s V -l version -d 'Print version'
