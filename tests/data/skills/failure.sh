#!/bin/sh
# A valid reply that reports failure.
cat > /dev/null
echo '{"protocol": "tasp.skill/1", "outcome": "failure", "message": "eraser slipped out of the gripper"}'
