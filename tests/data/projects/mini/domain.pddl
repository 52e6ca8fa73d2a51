; project_test fixture domain.
(define (domain mini)
  (:requirements :strips :typing :negative-preconditions)
  (:types robot location region door item surface)
  (:constants home - location)
  (:predicates
    (at ?r - robot ?l - location)
    (hand-empty ?r - robot)
    (holding ?r - robot ?i - item)
    (on ?i - item ?s - surface)
    (open ?d - door)
    (clean ?s - surface)
    (blocks ?obstacle - object ?target - object))
  (:action goto
    :parameters (?r - robot ?from - location ?to - location ?g - region)
    :precondition (at ?r ?from)
    :effect (and (at ?r ?to) (not (at ?r ?from))))
  (:action open-door
    :parameters (?r - robot ?d - door)
    :precondition (and (hand-empty ?r) (not (open ?d)))
    :effect (open ?d))
  (:action pick
    :parameters (?r - robot ?i - item ?s - surface)
    :precondition (and (hand-empty ?r) (on ?i ?s))
    :effect (and (holding ?r ?i) (not (hand-empty ?r)) (not (on ?i ?s))))
  (:action place
    :parameters (?r - robot ?i - item ?s - surface)
    :precondition (holding ?r ?i)
    :effect (and (on ?i ?s) (hand-empty ?r) (not (holding ?r ?i))))
  (:action wipe
    :parameters (?r - robot ?s - surface)
    :precondition (hand-empty ?r)
    :effect (clean ?s)))
