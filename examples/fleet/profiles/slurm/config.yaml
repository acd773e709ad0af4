# A Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm):
#   snakemake --profile profiles/slurm
# Each recording's rules become jobs; the partition, account and limits below are the
# site's to set. The tools must be on the compute nodes' PATH or in config `bin`.
executor: slurm
jobs: 100
latency-wait: 60
retries: 1
printshellcmds: true
default-resources:
  slurm_partition: "main"
  slurm_account: "imu-study"
  mem_mb: 1000
  runtime: 20
  cpus_per_task: 1
config:
  - bin=../../target/release
