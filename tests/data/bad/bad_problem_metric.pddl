; expect: 5:20: `:metric maximize` is not supported
(define (problem p) (:domain ok)
  (:objects a b - block)
  (:init (clear a) (clear b))
  (:goal (on a b)) (:metric maximize (total-cost)))
