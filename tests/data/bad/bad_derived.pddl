; expect: 5:3: derived predicates (`:derived`) are not supported
(define (domain d)
  (:requirements :strips)
  (:predicates (p) (q))
  (:derived (q) (p)))
