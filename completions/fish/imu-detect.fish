complete -c imu-detect -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-detect -l detector -d 'The detector (default glrt)' -r -f -a "glrt\t'SHOE: T = (1/W) Σ [‖yᵃ − g ȳᵃ/‖ȳᵃ‖‖²/σₐ² + ‖yᵍ‖²/σ_g²]'
mv\t'Acceleration moving variance: (1/(σₐ² W)) Σ ‖yᵃ − ȳᵃ‖²'
mag\t'Acceleration magnitude: (1/(σₐ² W)) Σ (‖yᵃ‖ − g)²'
are\t'Angular-rate energy: (1/(σ_g² W)) Σ ‖yᵍ‖²'
aided\t'GLRT against the gravity direction carried by the gyro from the last rest'"
complete -c imu-detect -l window -d 'Window, s (default 0.05)' -r
complete -c imu-detect -s w -l samples -d 'Window in samples (instead of --window)' -r
complete -c imu-detect -l threshold -d 'Threshold γ on T' -r
complete -c imu-detect -l pfa -d 'False-alarm probability that sets γ (calling a still sensor moving; default 10⁻³)' -r
complete -c imu-detect -l sigma-a -d 'Accelerometer white-noise σ per sample, m/s²' -r
complete -c imu-detect -l sigma-g -d 'Gyroscope white-noise σ per sample, rad/s' -r
complete -c imu-detect -l noise -d 'A noise report (imukit.noise.v1) giving σ per column (white density × √rate)' -r -F
complete -c imu-detect -l calib -d 'A calibration (imukit.calib.v1) whose gyro offset is removed first' -r -F
complete -c imu-detect -l init-rest -d 'Initial rest, s: σ, gyro bias and the first gravity direction come from it (default: the longest still stretch starting in the first 10 s, found in the data)' -r
complete -c imu-detect -l min-still -d 'Still runs shorter than this are called moving, s' -r
complete -c imu-detect -l min-move -d 'Moving runs shorter than this are called still, s' -r
complete -c imu-detect -l preset -d 'Settings for a use: its detector, window, σ and threshold, each replaced by the flag that gives it' -r -f -a "foot\t'Foot-mounted walking: glrt, 0.025 s window, σₐ = 0.01 m/s², σ_g = 0.1 °/s, γ = 3·10⁵ (OpenShoe\'s values, γ raised for the real stances\' micro-motion)'"
complete -c imu-detect -l tap-pfa -d 'Events: the probability per sample that white noise passes the taps\' local test (a jump of ‖a‖ over its surrounding median × √χ²₁(1 − P)/0.6745)' -r
complete -c imu-detect -l tap-min -d 'Events: the smallest jump of ‖a‖ in one sample that is a tap, m/s² (default g)' -r
complete -c imu-detect -l tune -d 'A truth file with t and still: print detection and false-alarm rates over γ (CSV)' -r -F
complete -c imu-detect -l g -d 'Gravity, m/s²' -r
complete -c imu-detect -l events -d 'Write one row per event instead of the labelled rows: still/moving segments, and the rotations, translations and taps within them'
complete -c imu-detect -l events-json -d 'The events as JSON (`imukit.events.v1`: the same fields, nulls where one does not apply) instead of CSV'
complete -c imu-detect -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-detect -s V -l version -d 'Print version'
