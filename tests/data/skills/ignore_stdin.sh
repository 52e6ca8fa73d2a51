#!/bin/sh
# Never reads its input: answers at once and exits.
echo '{"protocol": "tasp.skill/1", "outcome": "success", "message": "did not read"}'
