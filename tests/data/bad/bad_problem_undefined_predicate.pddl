; expect: 5:11: undefined predicate `above`
(define (problem p) (:domain ok)
  (:objects a b - block)
  (:init (clear a))
  (:goal (above a b)))
