#!/bin/sh
# Echoes the request on stderr and replies success (for inspecting requests).
cat >&2
echo '{"protocol": "tasp.skill/1", "outcome": "success"}'
