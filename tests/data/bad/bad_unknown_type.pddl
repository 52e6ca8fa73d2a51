; expect: 5:24: unknown type `u`
(define (domain d)
  (:requirements :strips :typing)
  (:types t)
  (:predicates (p ?x - u))
  (:action a :parameters (?x - t) :precondition (p ?x) :effect (not (p ?x))))
