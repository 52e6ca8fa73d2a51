; expect: 5:3: unbalanced parenthesis: '(' opened at 5:3 is never closed
(define (domain d)
  (:requirements :strips)
  (:predicates (p))
  (:action a :parameters () :precondition (p) :eff
