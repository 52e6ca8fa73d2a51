; expect: 2:1: problem `p` has no `:goal`
(define (problem p) (:domain ok)
  (:objects a b - block)
  (:init (clear a)))
