; expect: 4:25: unmatched ')'
(define (domain d)
  (:requirements :strips)
  (:predicates (p) (q)))))
