#!/bin/sh
# Reads the request, answers with something that is not JSON.
cat > /dev/null
echo '{"protocol": "tasp.skill/1",'
echo '  "outcome": success}'
