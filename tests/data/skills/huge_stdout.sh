#!/bin/sh
# Writes 3 MB on stdout and 3 MB on stderr (more than the limits).
cat > /dev/null
head -c 3000000 /dev/zero | tr '\0' 'x' >&2 &
head -c 3000000 /dev/zero | tr '\0' 'x'
wait
