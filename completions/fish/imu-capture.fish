complete -c imu-capture -s o -l output -d 'Write to this file instead of standard output' -r -F
complete -c imu-capture -s f -l format -d 'Input format' -r -f -a "auto\t'Tell from the first line: arduino7, x-io, EuRoC, or a CSV with canonical names'
arduino7\t'The thesis\'s logger: `ax ay az gx gy gz dt` (counts, ms), no header'
csv\t'A CSV with a header (or `--columns`); `--map` and `--scale` adapt it'
xio\t'x-io Technologies\' CSV: `Time (s)`, `Gyroscope X (deg/s)`, `Accelerometer X (g)`, …'
euroc\t'ASL/EuRoC `imu0/data.csv`: `#timestamp [ns]`, `w_RS_S_x [rad s^-1]`, `a_RS_S_x [m s^-2]`, …'"
complete -c imu-capture -l accel-range -d 'Accelerometer range of an Arduino log: 2g, 4g, 8g or 16g (16384/8192/4096/2048 LSB per g)' -r
complete -c imu-capture -l gyro-range -d 'Gyroscope range of an Arduino log in °/s: 250, 500, 1000 or 2000 (131/65.5/32.8/16.4 LSB per °/s)' -r
complete -c imu-capture -l g -d 'Gravity in m/s², for the g in ranges and in `--scale …=g`' -r
complete -c imu-capture -l map -d 'Output columns from input columns: `t=Time,ax=AccX,…` (only these are written)' -r
complete -c imu-capture -l scale -d 'Factors to SI per output column, numbers or units: `ax=g,gx=deg/s,t=ms`' -r
complete -c imu-capture -l columns -d 'Names of the columns of a headerless input, in order (implies `--no-header`)' -r
complete -c imu-capture -l delimiter -d 'Field separator of CSV inputs' -r -f -a "auto\t'Comma, semicolon or tab if the first line has one, else runs of blanks'
comma\t'`,`'
semicolon\t'`;`'
tab\t'Tab'
whitespace\t'Runs of spaces and tabs'"
complete -c imu-capture -l join -d 'A second file with the same time stamps whose columns are added (IMU-TK\'s gyro file)' -r -F
complete -c imu-capture -l join-columns -d 'Names of the columns of a headerless `--join` file (default: it has a header)' -r
complete -c imu-capture -l precision -d 'Write floats with this many decimals instead of shortest round-trip form' -r
complete -c imu-capture -l port -d 'Capture live from this serial device (Arduino format) instead of a file' -r
complete -c imu-capture -l baud -d 'Baud rate of `--port`' -r
complete -c imu-capture -l samples -d 'Stop after this many samples' -r
complete -c imu-capture -l duration -d 'Stop a live capture after this many seconds' -r
complete -c imu-capture -l raw -d 'Keep sensor values in counts, in columns named `ax_raw` … `gz_raw`'
complete -c imu-capture -l no-header -d 'The input has no header row (give the names with `--columns`)'
complete -c imu-capture -l dedup -d 'Drop samples whose time equals the previous sample\'s'
complete -c imu-capture -l strict -d 'Stop at the first garbled Arduino line instead of skipping it'
complete -c imu-capture -s q -l quiet -d 'No summary and no warnings on stderr'
complete -c imu-capture -s h -l help -d 'Print help (see more with \'--help\')'
complete -c imu-capture -s V -l version -d 'Print version'
