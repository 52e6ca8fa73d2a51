; expect: 4:21: duplicate predicate `p` (first declared at 4:17)
(define (domain d)
  (:requirements :strips)
  (:predicates (p) (p ?x)))
