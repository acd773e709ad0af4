complete -c imu-eval -l mask -d 'Attitude: score only the truth rows where this column is not 0 (BROAD\'s `movement`)' -r
complete -c imu-eval -l heading-offset -d 'Attitude: `remove` the mean heading offset first (6D estimates, whose heading is arbitrary; the default) or `keep` it (9D estimates with a magnetometer)' -r -f -a "remove\t'Remove it (6D estimates)'
keep\t'Keep it (9D estimates)'"
complete -c imu-eval -l tolerance -d 'Events: a found point event (a tap) matches a true one within this many s' -r
complete -c imu-eval -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-eval -l align -d 'Align the estimate by yaw and translation first'
complete -c imu-eval -l attitude -d 'Compare attitudes only (imukit.attitude-eval.v1): inclination and heading error. Chosen by itself when the truth has qw,qx,qy,qz and no px,py,pz'
complete -c imu-eval -l events -d 'Compare event lists (imukit.events-eval.v1): the truth `kind,start,end[,frequency]` (imu-sim --truth-events), the estimate imu-detect --events. Chosen by itself when the truth has a `kind` column'
complete -c imu-eval -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-eval -s V -l version -d 'Print version'
