; The jar j0 (closed), the knife k0 and the bread b0 on the table in front
; of the two arms; the hands are the dual iiwa's end effectors.
(define (problem sandwich)
  (:domain peanut-butter)
  (:objects left_hand right_hand - hand j0 - jar k0 - knife b0 - bread)
  (:init (free left_hand) (free right_hand) (on-table j0) (on-table k0) (on-table b0))
  (:goal (spread b0)))
