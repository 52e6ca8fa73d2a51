#!/bin/sh
# Reads the request, answers with the contents of the file named by $1.
cat > /dev/null
cat "$1"
