complete -c imu-attitude -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-attitude -l filter -d 'The filter' -r -f -a "vqf\t'VQF: inclination from the accelerometer low-passed in an almost-inertial frame, gyro bias at rest and in motion, magnetic disturbance rejection'
madgwick\t'Madgwick\'s gradient descent'
mahony\t'Mahony\'s explicit complementary filter'"
complete -c imu-attitude -l init-rest -d 'Initial rest, s (default: the longest still stretch starting in the first 10 s, found in the data; the initial attitude is levelled on it)' -r
complete -c imu-attitude -l init-rpy -d 'Initial roll,pitch,yaw in degrees (default: levelled on the initial rest, yaw 0)' -r
complete -c imu-attitude -l rates -d 'VQF: what a gyro sample is: `mean` over the interval it ends (real sensors, after their digital low-pass; the paper\'s) or `instant` (simulators such as imu-sim: integrated by the trapezoid with the coning term)' -r -f -a "mean\t'The mean rate over the interval the sample ends'
instant\t'The rate at the sample\'s instant'"
complete -c imu-attitude -l rate -d 'The sample rate of the filters\' coefficients, Hz (default: from the time stamps)' -r
complete -c imu-attitude -l tau-acc -d 'VQF: time constant of the accelerometer low-pass, s' -r
complete -c imu-attitude -l tau-bias -d 'VQF: time constant of the accelerometer low-pass behind the gyro-bias estimate in motion once the bias is learnt, s (default: 2 × --tau-acc; at most --tau-acc: the paper\'s, the same one)' -r
complete -c imu-attitude -l tau-mag -d 'VQF: time constant of the magnetometer heading correction, s' -r
complete -c imu-attitude -l beta -d 'Madgwick: gain β, rad/s (default 0.033 in 6D, 0.041 in 9D)' -r
complete -c imu-attitude -l kp -d 'Mahony: proportional gain, 1/s' -r
complete -c imu-attitude -l ki -d 'Mahony: integral gain, 1/s²' -r
complete -c imu-attitude -l precision -d 'Write floats with this many decimals' -r
complete -c imu-attitude -l mag -d 'Use the magnetometer (mx,my,mz, any unit): 9D, heading from the field'
complete -c imu-attitude -l offline -d 'Non-causal VQF over the whole record (VQF only)'
complete -c imu-attitude -l bias -d 'Add the gyro bias estimate bgx,bgy,bgz, rad/s'
complete -c imu-attitude -l sd -d 'Add the filter\'s inclination and heading uncertainty tilt_sd,heading_sd, degrees (VQF, causal)'
complete -c imu-attitude -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-attitude -s V -l version -d 'Print version'
