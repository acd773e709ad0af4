# table.csv (imu-collect) -> t (the subject number), session1..session4: final error as
# % of the path, for imu-svg --plot time.
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
  s = $col["subject"] + 0; n = $col["session"] + 0
  v[s, n] = $col["final_error_pct"]; if (s > max) max = s
}
END {
  print "t,session1,session2,session3,session4"
  for (s = 1; s <= max; s++) print s "," v[s, 1] "," v[s, 2] "," v[s, 3] "," v[s, 4]
}
