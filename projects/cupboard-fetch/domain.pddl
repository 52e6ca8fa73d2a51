; Fetching from a cupboard: things inside a closed cupboard cannot be taken
; out, opening it is an action of its own (a skill that swings the door).
(define (domain cupboard-fetch)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions)
  (:types place item - object
          cupboard surface - place)
  (:predicates
    (open ?c - cupboard)
    (in ?i - item ?c - cupboard)
    (on ?i - item ?s - surface)
    (holding ?i - item)
    (hand-empty))

  (:action open-door
    :parameters (?c - cupboard)
    :precondition (and (hand-empty) (not (open ?c)))
    :effect (open ?c))

  ; From a surface, or out of an open cupboard.
  (:action pick
    :parameters (?i - item ?p - place)
    :precondition (and (hand-empty)
                       (or (on ?i ?p) (and (in ?i ?p) (open ?p))))
    :effect (and (holding ?i) (not (hand-empty)) (not (on ?i ?p)) (not (in ?i ?p))))

  (:action place
    :parameters (?i - item ?s - surface)
    :precondition (holding ?i)
    :effect (and (on ?i ?s) (hand-empty) (not (holding ?i)))))
