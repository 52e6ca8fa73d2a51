#!/bin/sh
# Answers, but leaves a background process holding stdout open.
cat > /dev/null
sleep 100 &
echo '{"protocol": "tasp.skill/1", "outcome": "success"}'
