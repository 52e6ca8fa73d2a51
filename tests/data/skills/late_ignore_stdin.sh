#!/bin/sh
# Reads a little of its input, lets the pipe fill up, then exits.
head -c 1000 > /dev/null
sleep 0.2
echo '{"protocol": "tasp.skill/1", "outcome": "success"}'
