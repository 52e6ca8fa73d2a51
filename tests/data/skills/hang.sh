#!/bin/sh
# Says its pid on stderr, then never answers.
echo "$$" >&2
exec sleep 100
