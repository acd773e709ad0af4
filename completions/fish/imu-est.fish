complete -c imu-est -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-est -l model -d 'The estimator' -r -f -a "point\t'Per sample: θ̂ = (HᵀC⁻¹H)⁻¹HᵀC⁻¹(x − O) with H = S⁻¹ from the calibration (thesis 3.3.1)'
const\t'Constant over blocks of n samples (thesis 3.3.2)'
line\t'Line At + B over blocks of n samples, in the real times (thesis 3.3.3)'
quad\t'Quadratic At² + Bt + C over blocks of n samples (thesis 3.3.4)'
sg\t'Savitzky–Golay: a centred sliding polynomial fit of --degree over n samples, no block edges'
kalman\t'Kalman filter per axis (streaming)'
rts\t'Rauch–Tung–Striebel smoother over the whole series'
ar\t'The smoother with an AR(p) (or ARMA) signal model: `--model rts --signal ar`'"
complete -c imu-est -s n -l n -d 'Samples per block or window (both sensors)' -r
complete -c imu-est -l n-accel -d 'Samples per block for the accelerometer (default -n)' -r
complete -c imu-est -l n-gyro -d 'Samples per block for the gyroscope (default -n)' -r
complete -c imu-est -l degree -d 'Polynomial degree of `sg`' -r
complete -c imu-est -l calib -d 'A calibration file (imukit.calib.v1): H = S⁻¹ and the offsets O' -r -F
complete -c imu-est -l sigma-a -d 'Accelerometer white-noise σ per sample, m/s²' -r
complete -c imu-est -l sigma-g -d 'Gyroscope white-noise σ per sample, rad/s' -r
complete -c imu-est -l noise -d 'A noise report (imukit.noise.v1) giving σ per column (white density × √rate)' -r -F
complete -c imu-est -l columns -d 'Columns to estimate (default: the ax … gz present)' -r
complete -c imu-est -l signal -d 'Signal model of kalman/rts' -r -f -a "rw\t'Random walk: x_{k+1} = x_k + w, Var w = q·Δt'
cv\t'Constant velocity: value and rate, the rate a random walk'
ar\t'AR(p) (ARMA(p, q) with --ma-order) per sample, fitted by maximum likelihood'"
complete -c imu-est -l order -d 'AR order of the ar signal model: a number, or auto (BIC up to --max-order)' -r
complete -c imu-est -l max-order -d 'Highest AR order --order auto tries' -r
complete -c imu-est -l ma-order -d 'MA order of the ar signal model' -r
complete -c imu-est -l ar-model -d 'AR models per column from `imu-noise ar` (imukit.ar.v1) instead of fitting them' -r -F
complete -c imu-est -l q -d 'Process noise of kalman/rts (rw: units²/s; cv: units²/s³); default: fitted' -r
complete -c imu-est -l fit-window -d 'Seconds at the start over which kalman fits σ and q' -r
complete -c imu-est -l precision -d 'Write floats with this many decimals' -r
complete -c imu-est -l sd -d 'Add <col>_sd columns'
complete -c imu-est -l crlb -d 'Print the Cramér–Rao bound of the model for the first block\'s times (JSON) and stop'
complete -c imu-est -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-est -s V -l version -d 'Print version'
