; Fetch the target from the table. Nothing here says that the obstacle
; stands in the way.
(define (problem fetch-target)
  (:domain obstacle-first)
  (:objects target obstacle - item table - surface)
  (:init (on target table) (on obstacle table) (hand-empty))
  (:goal (holding target)))
