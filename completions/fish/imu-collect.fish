complete -c imu-collect -l format -d 'Keep only documents of this kind (`eval` or `imukit.eval.v1`)' -r
complete -c imu-collect -s o -l output -d 'Write the table here instead of standard output' -r -F
complete -c imu-collect -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-collect -s V -l version -d 'Print version'
