# Print an optspec for argparse to handle cmd's options that are independent of any subcommand.
function __fish_imu_noise_global_optspecs
    string join \n o/output= columns= rate= lags= per-decade= segment= kalibr h/help V/version
end

function __fish_imu_noise_needs_command
    # Figure out if the current invocation already has a command.
    set -l cmd (commandline -opc)
    set -e cmd[1]
    argparse -s (__fish_imu_noise_global_optspecs) -- $cmd 2>/dev/null
    or return
    if set -q argv[1]
        # Also print the command, so this can be used to figure out what it is.
        echo $argv[1]
        return 1
    end
    return 0
end

function __fish_imu_noise_using_subcommand
    set -l cmd (__fish_imu_noise_needs_command)
    test -z "$cmd"
    and return 1
    contains -- $cmd[1] $argv
end

complete -c imu-noise -n "__fish_imu_noise_needs_command" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-noise -n "__fish_imu_noise_needs_command" -l columns -d 'Columns to analyse (default: the ax … gz present)' -r
complete -c imu-noise -n "__fish_imu_noise_needs_command" -l rate -d 'Sample rate, Hz (default: 1 / median dt of the t column)' -r
complete -c imu-noise -n "__fish_imu_noise_needs_command" -l lags -d 'Lags of the Ljung–Box test and the autocorrelation band count' -r
complete -c imu-noise -n "__fish_imu_noise_needs_command" -l per-decade -d 'Allan τ per decade' -r
complete -c imu-noise -n "__fish_imu_noise_needs_command" -l segment -d 'Welch segment length, samples' -r
complete -c imu-noise -n "__fish_imu_noise_needs_command" -l kalibr -d 'Write Kalibr\'s imu.yaml instead of the JSON report'
complete -c imu-noise -n "__fish_imu_noise_needs_command" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-noise -n "__fish_imu_noise_needs_command" -s V -l version -d 'Print version'
complete -c imu-noise -n "__fish_imu_noise_needs_command" -a "allan" -d 'Overlapping Allan deviation: tau, adev_<col>, adev_<col>_lo, adev_<col>_hi'
complete -c imu-noise -n "__fish_imu_noise_needs_command" -a "hist" -d 'Histogram: x_<col> (bin centre), count_<col>, gauss_<col> (expected count of the fitted normal)'
complete -c imu-noise -n "__fish_imu_noise_needs_command" -a "acf" -d 'Autocorrelation: lag, acf_<col>, and band (±1.96/√N)'
complete -c imu-noise -n "__fish_imu_noise_needs_command" -a "ar" -d 'AR(p) model per column (JSON imukit.ar.v1): coefficients, standard errors, innovation σ, roots, the order chosen by --criterion; --curve: the criterion per order as CSV'
complete -c imu-noise -n "__fish_imu_noise_needs_command" -a "psd" -d 'Welch PSD (Hann, 50 % overlap, one-sided): f, psd_<col> in units²/Hz'
complete -c imu-noise -n "__fish_imu_noise_needs_command" -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand allan" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-noise -n "__fish_imu_noise_using_subcommand allan" -l columns -d 'Columns to analyse (default: the ax … gz present)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand allan" -l rate -d 'Sample rate, Hz (default: 1 / median dt of the t column)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand allan" -l per-decade -d 'τ per decade, from one sample period to a tenth of the record' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand allan" -l taus -d 'Explicit τ values in s instead (rounded to whole samples)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand allan" -l fit -d 'Add the fitted noise terms: `#` comment lines before the header and fit_<col> columns'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand allan" -s h -l help -d 'Print help'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand hist" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-noise -n "__fish_imu_noise_using_subcommand hist" -l columns -d 'Columns to analyse (default: the ax … gz present)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand hist" -l rate -d 'Sample rate, Hz (default: 1 / median dt of the t column)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand hist" -l bins -d 'Number of bins' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand hist" -s h -l help -d 'Print help'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand acf" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-noise -n "__fish_imu_noise_using_subcommand acf" -l columns -d 'Columns to analyse (default: the ax … gz present)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand acf" -l rate -d 'Sample rate, Hz (default: 1 / median dt of the t column)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand acf" -l lags -d 'Largest lag' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand acf" -s h -l help -d 'Print help'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -l columns -d 'Columns to analyse (default: the ax … gz present)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -l rate -d 'Sample rate, Hz (default: 1 / median dt of the t column)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -l method -d 'Estimator: Burg, or Yule–Walker (Levinson–Durbin)' -r -f -a "burg\t'Burg: forward and backward prediction errors minimised together (stable, good on short series)'
yule-walker\t'Yule–Walker: the sample autocovariances (biased estimator) and Levinson–Durbin'"
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -l criterion -d 'Order selection' -r -f -a "aic\t'Akaike: N ln σ̂²_p + 2p'
aicc\t'AIC corrected for small samples: AIC + 2p(p + 1)/(N − p − 1)'
bic\t'Bayesian (Schwarz): N ln σ̂²_p + p ln N'"
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -l max-order -d 'Largest order tried' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -l order -d 'Fit this order instead of choosing one' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -l arma -d 'Fit ARMA(P,Q) by exact maximum likelihood (Kalman filter) instead' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -l curve -d 'Write `order,<criterion>_<col>` (CSV) instead of the models'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -l white -d 'Fit AR(p) plus white measurement noise by exact maximum likelihood, the order by --criterion (adds measurement_sd)'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand ar" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand psd" -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-noise -n "__fish_imu_noise_using_subcommand psd" -l columns -d 'Columns to analyse (default: the ax … gz present)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand psd" -l rate -d 'Sample rate, Hz (default: 1 / median dt of the t column)' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand psd" -l segment -d 'Segment length, samples' -r
complete -c imu-noise -n "__fish_imu_noise_using_subcommand psd" -s h -l help -d 'Print help'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand help; and not __fish_seen_subcommand_from allan hist acf ar psd help" -f -a "allan" -d 'Overlapping Allan deviation: tau, adev_<col>, adev_<col>_lo, adev_<col>_hi'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand help; and not __fish_seen_subcommand_from allan hist acf ar psd help" -f -a "hist" -d 'Histogram: x_<col> (bin centre), count_<col>, gauss_<col> (expected count of the fitted normal)'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand help; and not __fish_seen_subcommand_from allan hist acf ar psd help" -f -a "acf" -d 'Autocorrelation: lag, acf_<col>, and band (±1.96/√N)'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand help; and not __fish_seen_subcommand_from allan hist acf ar psd help" -f -a "ar" -d 'AR(p) model per column (JSON imukit.ar.v1): coefficients, standard errors, innovation σ, roots, the order chosen by --criterion; --curve: the criterion per order as CSV'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand help; and not __fish_seen_subcommand_from allan hist acf ar psd help" -f -a "psd" -d 'Welch PSD (Hann, 50 % overlap, one-sided): f, psd_<col> in units²/Hz'
complete -c imu-noise -n "__fish_imu_noise_using_subcommand help; and not __fish_seen_subcommand_from allan hist acf ar psd help" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
