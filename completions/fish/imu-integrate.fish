complete -c imu-integrate -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-integrate -l method -d 'Integration scheme' -r -f -a "quadratic\t'Third order: rate and navigation-frame acceleration follow the quadratic through the last three samples (Adams–Moulton, any spacing), attitude by the exponential map of the integrated rate plus the coning term; second order on the first step and after a duplicated time stamp'
trapezoid\t'Second order: rate and acceleration linear over each interval (trapezoid), attitude by the exponential map of the mean rate plus the coning term'
thesis\t'The thesis\'s eq. 3.11–3.12 in its own order: v_n = a_n Δt + v_{n−1}, then x_n = ½ a_n Δt² + v_n Δt + x_{n−1}, with the sample\'s own acceleration'"
complete -c imu-integrate -l init-rest -d 'Initial rest, s (levelling, gyro bias, accelerometer offset, σ); default: the longest still stretch starting in the first 10 s, found in the data' -r
complete -c imu-integrate -l init-rpy -d 'Initial roll,pitch,yaw in degrees instead of levelling' -r
complete -c imu-integrate -l attitude -d 'Where the attitude comes from: `own` (the gyro\'s; with --zupt, the filter\'s) or `columns`, the input\'s qw..qz (e.g. from imu-attitude), with --zupt taken as measurements of σ tilt_sd,heading_sd (input columns) or --attitude-sd' -r -f -a "own\t'Propagated from the gyro (and, with --zupt, corrected by the filter)'
columns\t'The input\'s qw,qx,qy,qz (imu-attitude\'s or any filter\'s, sensor → navigation); with --zupt they are the filter\'s attitude measurements'"
complete -c imu-integrate -l attitude-sd -d 'σ of the input attitude where it has no tilt_sd,heading_sd columns: RMS tilt and heading, degrees (with --attitude columns --zupt)' -r
complete -c imu-integrate -l zupt-sd -d 'σ of a zero-velocity pseudo-measurement, m/s' -r
complete -c imu-integrate -l level-sd -d 'σ of the flat-floor height, m' -r
complete -c imu-integrate -l sigma-a -d 'Accelerometer white-noise σ per sample, m/s²' -r
complete -c imu-integrate -l sigma-g -d 'Gyroscope white-noise σ per sample, rad/s' -r
complete -c imu-integrate -l noise -d 'A noise report (imukit.noise.v1) giving σ per column (white density × √rate)' -r -F
complete -c imu-integrate -l accel-bias-sd -d 'Initial σ of the accelerometer bias across gravity (a good calibration\'s), m/s²' -r
complete -c imu-integrate -l accel-bias-rw -d 'Accelerometer bias random walk, m/s²/√s' -r
complete -c imu-integrate -l gyro-bias-rw -d 'Gyroscope bias random walk, rad/s/√s' -r
complete -c imu-integrate -l g -d 'Gravity, m/s²' -r
complete -c imu-integrate -l precision -d 'Write floats with this many decimals' -r
complete -c imu-integrate -l 2d -d 'Planar: vertical acceleration and velocity forced to zero (thesis 3.3)'
complete -c imu-integrate -l zupt -d 'Error-state Kalman filter with zero-velocity updates where `still` is 1'
complete -c imu-integrate -l smooth -d 'Rauch–Tung–Striebel smoothing over the whole record (with --zupt)'
complete -c imu-integrate -l level -d 'Flat floor: the height at a rest equals the previous rest\'s (with --zupt)'
complete -c imu-integrate -l zaru -d 'Zero angular rate at rest as well (with --zupt)'
complete -c imu-integrate -l sd -d 'Add px_sd..vz_sd, the filter\'s (or smoother\'s) standard deviations (with --zupt)'
complete -c imu-integrate -l euler -d 'Add roll, pitch, yaw (degrees)'
complete -c imu-integrate -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-integrate -s V -l version -d 'Print version'
