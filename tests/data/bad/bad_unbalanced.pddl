; expect: 7:19: unbalanced parenthesis: '(' opened at 7:19 is never closed
(define (domain d)
  (:requirements :strips)
  (:predicates (p) (q))
  (:action a
    :parameters ()
    :precondition (and (p)
    :effect (and (q) (not (p)))))
