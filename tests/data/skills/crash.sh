#!/bin/sh
# Kills itself with SIGSEGV (no core file).
ulimit -c 0
kill -s SEGV $$
