; expect: 4:17: undefined object `c`
(define (problem p) (:domain ok)
  (:objects a b - block)
  (:init (clear c))
  (:goal (on a b)))
