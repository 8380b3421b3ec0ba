# bench_export.sh is a shell script (run it directly); nothing to build.
