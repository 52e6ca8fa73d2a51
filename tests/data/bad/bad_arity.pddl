; expect: 7:19: wrong number of arguments for predicate `on`: 1 given, 2 expected
(define (domain d)
  (:requirements :strips)
  (:predicates (on ?x ?y))
  (:action a
    :parameters (?x ?y)
    :precondition (on ?x)
    :effect (on ?x ?y)))
