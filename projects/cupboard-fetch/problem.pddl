; The mug is in the closed cupboard c1; put it on the table.
(define (problem fetch-mug)
  (:domain cupboard-fetch)
  (:objects c1 - cupboard table - surface mug - item)
  (:init (in mug c1) (hand-empty))
  (:goal (on mug table)))
