complete -c imu -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu -s V -l version -d 'Print version'
