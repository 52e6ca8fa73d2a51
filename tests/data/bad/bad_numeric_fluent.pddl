; expect: 9:18: numeric effect `decrease` on `fuel` is not supported
(define (domain d)
  (:requirements :strips :numeric-fluents)
  (:predicates (p))
  (:functions (fuel))
  (:action a
    :parameters ()
    :precondition (p)
    :effect (and (decrease (fuel) 1))))
