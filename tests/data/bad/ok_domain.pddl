; A small valid domain that the bad_problem_* files are checked against.
(define (domain ok)
  (:requirements :strips :typing)
  (:types block table - object)
  (:predicates (on ?x - block ?y - block) (clear ?x - block) (ontable ?x - block ?t - table))
  (:action move
    :parameters (?x - block ?y - block)
    :precondition (and (clear ?x) (clear ?y))
    :effect (and (on ?x ?y) (not (clear ?y)))))
