# Print an optspec for argparse to handle cmd's options that are independent of any subcommand.
function __fish_imu_calib_global_optspecs
    string join \n h/help V/version
end

function __fish_imu_calib_needs_command
    # Figure out if the current invocation already has a command.
    set -l cmd (commandline -opc)
    set -e cmd[1]
    argparse -s (__fish_imu_calib_global_optspecs) -- $cmd 2>/dev/null
    or return
    if set -q argv[1]
        # Also print the command, so this can be used to figure out what it is.
        echo $argv[1]
        return 1
    end
    return 0
end

function __fish_imu_calib_using_subcommand
    set -l cmd (__fish_imu_calib_needs_command)
    test -z "$cmd"
    and return 1
    contains -- $cmd[1] $argv
end

complete -c imu-calib -n "__fish_imu_calib_needs_command" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-calib -n "__fish_imu_calib_needs_command" -s V -l version -d 'Print version'
complete -c imu-calib -n "__fish_imu_calib_needs_command" -f -a "fit" -d 'Fit a calibration to a multi-position or Ferraris recording (or averaged positions)'
complete -c imu-calib -n "__fish_imu_calib_needs_command" -f -a "apply" -d 'Correct a recording: A = S(V − O), ω = S_g(V_g − O_g), other columns unchanged'
complete -c imu-calib -n "__fish_imu_calib_needs_command" -f -a "check" -d 'Residuals of |a| − g on a static recording, before and after (JSON)'
complete -c imu-calib -n "__fish_imu_calib_needs_command" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l positions -d 'Averaged positions instead of a recording: a CSV with ax,ay,az (or ax_raw,…) per row' -r -F
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l accel-model -d 'Accelerometer model' -r -f -a "frosio\t'Symmetric S and offset O (thesis eq. 3.3; Frosio 2009)'
full\t'Lower-triangular misalignment × diagonal scale, and bias (imu_tk)'
diagonal\t'Per-axis scale and offset (S diagonal): six parameters, which six orientations (each axis up and down) determine'"
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l gyro-model -d 'Gyroscope model' -r -f -a "offset\t'S = I, O = the mean over all static intervals (thesis 3.2.4)'
full\t'General 3×3 S fitted to the rotations between static intervals, O as for `offset`'"
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l solver -d 'Accelerometer solver' -r -f -a "lm\t'Levenberg–Marquardt (converges in a handful of iterations)'
nm\t'Nelder–Mead, as the thesis\'s fminsearch (Frosio model only)'"
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l g -d 'Local gravity, m/s²' -r
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l window -d 'Window of the stillness test, s' -r
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l init-static -d 'A known initial rest, s, whose noise sets the stillness levels (default: the quiet windows of the whole recording)' -r
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l min-static -d 'Shortest static interval kept, s' -r
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l threshold -d 'Stillness threshold as a multiple of the noise floor (default: the best accelerometer fit of 3, 4, 6, 8 and 12, as imu_tk searches)' -r
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l protocol -d 'The recording\'s protocol' -r -f -a "auto\t'Recognised from the recording: Ferraris when it holds the six faces and a turn about each axis, multi-position otherwise'
multipos\t'Static orientations joined by rotations (imu_tk; at least 9 orientations)'
ferraris\t'Six faces (each axis up and down) and a turn of known angle about each axis'"
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l turn-angle -d 'Angle of each Ferraris turn, degrees (its sign comes from the data)' -r
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -l sections -d 'The Ferraris session\'s faces and turns marked by hand: a CSV of section,start,end (sample indices from the first data row, end excluded; imucal\'s names x_p, x_a, …, z_rot) or imucal\'s JSON section list. Implies --protocol ferraris' -r -F
complete -c imu-calib -n "__fish_imu_calib_using_subcommand fit" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-calib -n "__fish_imu_calib_using_subcommand apply" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-calib -n "__fish_imu_calib_using_subcommand apply" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-calib -n "__fish_imu_calib_using_subcommand apply" -s h -l help -d 'Print help'
complete -c imu-calib -n "__fish_imu_calib_using_subcommand check" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-calib -n "__fish_imu_calib_using_subcommand check" -l precision -d 'Write floats with this many decimals' -r
complete -c imu-calib -n "__fish_imu_calib_using_subcommand check" -s h -l help -d 'Print help'
complete -c imu-calib -n "__fish_imu_calib_using_subcommand help; and not __fish_seen_subcommand_from fit apply check help" -f -a "fit" -d 'Fit a calibration to a multi-position or Ferraris recording (or averaged positions)'
complete -c imu-calib -n "__fish_imu_calib_using_subcommand help; and not __fish_seen_subcommand_from fit apply check help" -f -a "apply" -d 'Correct a recording: A = S(V − O), ω = S_g(V_g − O_g), other columns unchanged'
complete -c imu-calib -n "__fish_imu_calib_using_subcommand help; and not __fish_seen_subcommand_from fit apply check help" -f -a "check" -d 'Residuals of |a| − g on a static recording, before and after (JSON)'
complete -c imu-calib -n "__fish_imu_calib_using_subcommand help; and not __fish_seen_subcommand_from fit apply check help" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
