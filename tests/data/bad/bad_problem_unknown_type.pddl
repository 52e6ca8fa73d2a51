; expect: 3:29: unknown type `sphere`
(define (problem p) (:domain ok)
  (:objects a b - block c - sphere)
  (:init (clear a) (clear b))
  (:goal (on a b)))
