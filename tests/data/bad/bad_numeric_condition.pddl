; expect: 8:19: numeric comparison `>=` is not supported
(define (domain d)
  (:requirements :strips :numeric-fluents)
  (:predicates (p))
  (:functions (fuel))
  (:action a
    :parameters ()
    :precondition (>= (fuel) 1)
    :effect (not (p))))
