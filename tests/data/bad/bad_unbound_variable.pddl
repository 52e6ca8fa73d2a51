; expect: 8:24: unbound variable `?z`
(define (domain d)
  (:requirements :strips)
  (:predicates (p ?x) (q ?x ?y))
  (:action a
    :parameters (?x)
    :precondition (p ?x)
    :effect (and (q ?x ?z))))
