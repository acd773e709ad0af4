# Print an optspec for argparse to handle cmd's options that are independent of any subcommand.
function __fish_imu_sim_global_optspecs
    string join \n rate= seed= sensor= format= truth= params= accel-range= gyro-range= g= jitter= precision= o/output= speed= taps= tap-amplitude= vibration= vibration-band= free-fall= truth-events= h/help V/version
end

function __fish_imu_sim_needs_command
    # Figure out if the current invocation already has a command.
    set -l cmd (commandline -opc)
    set -e cmd[1]
    argparse -s (__fish_imu_sim_global_optspecs) -- $cmd 2>/dev/null
    or return
    if set -q argv[1]
        # Also print the command, so this can be used to figure out what it is.
        echo $argv[1]
        return 1
    end
    return 0
end

function __fish_imu_sim_using_subcommand
    set -l cmd (__fish_imu_sim_needs_command)
    test -z "$cmd"
    and return 1
    contains -- $cmd[1] $argv
end

complete -c imu-sim -n "__fish_imu_sim_needs_command" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_needs_command" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_needs_command" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -s V -l version -d 'Print version'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -f -a "static" -d 'Held still in one orientation (noise studies); streams in constant memory'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -f -a "multipos" -d 'Static orientations spread over the sphere joined by smooth rotations (thesis 3.2.3)'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -f -a "ferraris" -d 'The Ferraris calibration session (imucal\'s order): the six faces held after an initial rest, then a turn of known angle about each axis while it points up'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -f -a "square" -d 'The thesis\'s horizontal square: translation only, pauses at the corners'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -f -a "circle" -d 'A turntable: the sensor on an arm rotating about z (the thesis\'s centrifuge)'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -f -a "figure8" -d 'A level figure-eight with the sensor heading along the path'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -f -a "walk" -d 'A foot-mounted gait: stances at rest, swings with lift and pitch'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -f -a "waypoints" -d 'A smooth motion through a CSV of `t,px,py,pz[,roll,pitch,yaw]` (s, m, degrees)'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -f -a "array" -d 'An IMU array on a rigid body: every sensor of --geometry on the motion that follows, each with its own error draw; one wide table ax.0…gz.(N−1) (DESIGN\'s <col>.<k>), the truth for the body origin. Sampled at the nominal rate (no jitter)'
complete -c imu-sim -n "__fish_imu_sim_needs_command" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l rpy -d 'Orientation as roll,pitch,yaw in degrees (ZYX)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l duration -d 'Length, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand static" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l positions -d 'Number of orientations (the first is level)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l hold -d 'Time held in each orientation, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l turn -d 'Time of each rotation, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l rest -d 'Initial rest in the first (level) orientation, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand multipos" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l rest -d 'Initial rest with +z up, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l hold -d 'Time held on each face and after each turn, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l move -d 'Time of each move between faces, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l turn -d 'Time of each turn, s (4 s for 360° is about hand speed)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l angle -d 'Angle of each turn, degrees (negative for clockwise)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand ferraris" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l side -d 'Side, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l leg -d 'Time per side, s (minimum-jerk legs)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l pause -d 'Pause at each corner, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l rest -d 'Rest at the start and the end, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l tilt -d 'Tilt of the frame about x, degrees (the unlevelled surface of thesis fig. 3.11)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand square" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l radius -d 'Arm radius, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l turns -d 'Turns at full speed' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l period -d 'Time per turn at full speed, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l spin -d 'Spin-up and spin-down time, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l rest -d 'Rest at the start and the end, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand circle" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l size -d 'Half-width of the figure, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l laps -d 'Laps at full speed' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l period -d 'Time per lap at full speed, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l ramp -d 'Speed-up and slow-down time, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l rest -d 'Rest at the start and the end, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand figure8" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l steps -d 'Steps of this foot' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l stride -d 'Forward distance per step, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l swing -d 'Swing time, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l stance -d 'Stance time, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l lift -d 'Peak foot lift, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l pitch -d 'Peak pitch of the foot in swing, degrees' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l heading -d 'Walking direction from +x, degrees' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l rest -d 'Rest before the first and after the last step, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand walk" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand waypoints" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l geometry -d 'The array: grid4x4x2, tetra, cube, line:N, point:N, or an imukit.array.v1 file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l spacing -d 'Pitch (grid, line) or edge (tetra, cube) of a preset, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l subset -d 'Use only these sensors (indices into the array, comma separated)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l origin -d 'Body origin: `centroid` (of the sensors used) or x,y,z in m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -l common-bias -d 'Share one bias among all sensors (the preset\'s offsets and Gauss–Markov bias, in the body frame); each sensor keeps its white noise and bias random walk. Default: each sensor draws its own offsets (the preset\'s per axis times a standard normal) and biases'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -f -a "static" -d 'Held still in one orientation (noise studies); streams in constant memory'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -f -a "multipos" -d 'Static orientations spread over the sphere joined by smooth rotations (thesis 3.2.3)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -f -a "ferraris" -d 'The Ferraris calibration session (imucal\'s order): the six faces held after an initial rest, then a turn of known angle about each axis while it points up'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -f -a "square" -d 'The thesis\'s horizontal square: translation only, pauses at the corners'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -f -a "circle" -d 'A turntable: the sensor on an arm rotating about z (the thesis\'s centrifuge)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -f -a "figure8" -d 'A level figure-eight with the sensor heading along the path'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -f -a "walk" -d 'A foot-mounted gait: stances at rest, swings with lift and pitch'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -f -a "waypoints" -d 'A smooth motion through a CSV of `t,px,py,pz[,roll,pitch,yaw]` (s, m, degrees)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints help" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l rpy -d 'Orientation as roll,pitch,yaw in degrees (ZYX)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l duration -d 'Length, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from static" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l positions -d 'Number of orientations (the first is level)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l hold -d 'Time held in each orientation, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l turn -d 'Time of each rotation, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l rest -d 'Initial rest in the first (level) orientation, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from multipos" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l rest -d 'Initial rest with +z up, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l hold -d 'Time held on each face and after each turn, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l move -d 'Time of each move between faces, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l turn -d 'Time of each turn, s (4 s for 360° is about hand speed)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l angle -d 'Angle of each turn, degrees (negative for clockwise)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from ferraris" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l side -d 'Side, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l leg -d 'Time per side, s (minimum-jerk legs)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l pause -d 'Pause at each corner, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l rest -d 'Rest at the start and the end, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l tilt -d 'Tilt of the frame about x, degrees (the unlevelled surface of thesis fig. 3.11)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from square" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l radius -d 'Arm radius, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l turns -d 'Turns at full speed' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l period -d 'Time per turn at full speed, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l spin -d 'Spin-up and spin-down time, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l rest -d 'Rest at the start and the end, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from circle" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l size -d 'Half-width of the figure, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l laps -d 'Laps at full speed' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l period -d 'Time per lap at full speed, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l ramp -d 'Speed-up and slow-down time, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l rest -d 'Rest at the start and the end, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from figure8" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l steps -d 'Steps of this foot' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l stride -d 'Forward distance per step, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l swing -d 'Swing time, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l stance -d 'Stance time, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l lift -d 'Peak foot lift, m' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l pitch -d 'Peak pitch of the foot in swing, degrees' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l heading -d 'Walking direction from +x, degrees' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l rest -d 'Rest before the first and after the last step, s' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from walk" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l rate -d 'Sample rate, Hz' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l seed -d 'Seed of every random choice (noise, clock jitter, orientations)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l sensor -d 'The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l format -d 'Output format' -r -f -a "si\t'The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s)'
arduino7\t'The thesis\'s Arduino log: `ax ay az gx gy gz dt` in counts and ms'"
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l truth -d 'Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l params -d 'Write the sensor parameters used here (JSON, imukit.sensor.v1)' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l accel-range -d 'Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l gyro-range -d 'Gyroscope range in °/s: 250, 500, 1000, 2000' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l g -d 'Gravity, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l jitter -d 'Standard deviation of the sample interval, ms (a polled logger loop; 0: none)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l speed -d 'Travel the motion\'s path at this many times its speed (0.5: half as fast, twice as long; velocities and rates scale by it, accelerations by its square)' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l taps -d 'Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a one-sample impulse of --tap-amplitude in a random direction' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l tap-amplitude -d 'Size of each tap\'s impulse, m/s²' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l vibration -d 'A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l vibration-band -d 'Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration\'s direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default: the whole record). Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l free-fall -d 'A free fall from T for DURATION (s): the specific force removed, the sensor\'s own errors kept. Repeatable' -r
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -l truth-events -d 'Write the injected events here: kind,start,end,amplitude,frequency (CSV; s, m/s², Hz) — the truth `imu-eval --events` scores a detection against' -r -F
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from waypoints" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from help" -f -a "static" -d 'Held still in one orientation (noise studies); streams in constant memory'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from help" -f -a "multipos" -d 'Static orientations spread over the sphere joined by smooth rotations (thesis 3.2.3)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from help" -f -a "ferraris" -d 'The Ferraris calibration session (imucal\'s order): the six faces held after an initial rest, then a turn of known angle about each axis while it points up'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from help" -f -a "square" -d 'The thesis\'s horizontal square: translation only, pauses at the corners'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from help" -f -a "circle" -d 'A turntable: the sensor on an arm rotating about z (the thesis\'s centrifuge)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from help" -f -a "figure8" -d 'A level figure-eight with the sensor heading along the path'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from help" -f -a "walk" -d 'A foot-mounted gait: stances at rest, swings with lift and pitch'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from help" -f -a "waypoints" -d 'A smooth motion through a CSV of `t,px,py,pz[,roll,pitch,yaw]` (s, m, degrees)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand array; and __fish_seen_subcommand_from help" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints array help" -f -a "static" -d 'Held still in one orientation (noise studies); streams in constant memory'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints array help" -f -a "multipos" -d 'Static orientations spread over the sphere joined by smooth rotations (thesis 3.2.3)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints array help" -f -a "ferraris" -d 'The Ferraris calibration session (imucal\'s order): the six faces held after an initial rest, then a turn of known angle about each axis while it points up'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints array help" -f -a "square" -d 'The thesis\'s horizontal square: translation only, pauses at the corners'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints array help" -f -a "circle" -d 'A turntable: the sensor on an arm rotating about z (the thesis\'s centrifuge)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints array help" -f -a "figure8" -d 'A level figure-eight with the sensor heading along the path'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints array help" -f -a "walk" -d 'A foot-mounted gait: stances at rest, swings with lift and pitch'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints array help" -f -a "waypoints" -d 'A smooth motion through a CSV of `t,px,py,pz[,roll,pitch,yaw]` (s, m, degrees)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints array help" -f -a "array" -d 'An IMU array on a rigid body: every sensor of --geometry on the motion that follows, each with its own error draw; one wide table ax.0…gz.(N−1) (DESIGN\'s <col>.<k>), the truth for the body origin. Sampled at the nominal rate (no jitter)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and not __fish_seen_subcommand_from static multipos ferraris square circle figure8 walk waypoints array help" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and __fish_seen_subcommand_from array" -f -a "static" -d 'Held still in one orientation (noise studies); streams in constant memory'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and __fish_seen_subcommand_from array" -f -a "multipos" -d 'Static orientations spread over the sphere joined by smooth rotations (thesis 3.2.3)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and __fish_seen_subcommand_from array" -f -a "ferraris" -d 'The Ferraris calibration session (imucal\'s order): the six faces held after an initial rest, then a turn of known angle about each axis while it points up'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and __fish_seen_subcommand_from array" -f -a "square" -d 'The thesis\'s horizontal square: translation only, pauses at the corners'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and __fish_seen_subcommand_from array" -f -a "circle" -d 'A turntable: the sensor on an arm rotating about z (the thesis\'s centrifuge)'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and __fish_seen_subcommand_from array" -f -a "figure8" -d 'A level figure-eight with the sensor heading along the path'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and __fish_seen_subcommand_from array" -f -a "walk" -d 'A foot-mounted gait: stances at rest, swings with lift and pitch'
complete -c imu-sim -n "__fish_imu_sim_using_subcommand help; and __fish_seen_subcommand_from array" -f -a "waypoints" -d 'A smooth motion through a CSV of `t,px,py,pz[,roll,pitch,yaw]` (s, m, degrees)'
