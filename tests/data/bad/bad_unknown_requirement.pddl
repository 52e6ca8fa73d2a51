; expect: 3:26: unknown requirement `:teleportation`
(define (domain d)
  (:requirements :strips :teleportation)
  (:predicates (p)))
