; Spot erases a board in the next room (the paper's mobile manipulation
; experiment, §V). The domain says what the skills do symbolically and
; nothing about the geometry: in particular no fact says that the open door
; is in the way of the board. `blocks` is the obstruction predicate of the
; project; no action adds it and the problem does not assert it. The TASP
; loop adds it when refining an action fails because an object is in the
; way (failure reasoning), and replans.
(define (domain spot-erase)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions
                 :equality :existential-preconditions :universal-preconditions
                 :conditional-effects)
  (:types place room item - object
          door chest surface board dock - place
          eraser - item)
  (:predicates
    (at ?p - place)                    ; the robot stands at a place
    (robot-in ?r - room)
    (in-room ?p - place ?r - room)     ; a door is in both rooms it joins
    (connects ?d - door ?from - room ?to - room)
    (open ?d - door)
    (opens-from ?d - door ?r - room)   ; the side the door opening skill works from
    (closes-from ?d - door ?r - room)  ; the side the door closing skill works from
    (drawer-open ?c - place)
    (in ?i - item ?c - place)          ; inside a chest's drawer
    (on ?i - item ?s - place)
    (holding ?i - item)
    (hand-empty)
    (erased ?b - board)
    (blocks ?obstacle - object ?target - place))

  ; Nobody can go to a place something blocks.
  (:action goto
    :parameters (?from - place ?to - place ?r1 - room ?r2 - room)
    :precondition (and (at ?from) (robot-in ?r1) (in-room ?to ?r2) (not (= ?from ?to))
                       (or (= ?r1 ?r2)
                           (exists (?d - door) (and (connects ?d ?r1 ?r2) (open ?d))))
                       (forall (?x - object) (not (blocks ?x ?to))))
    :effect (and (not (at ?from)) (at ?to) (not (robot-in ?r1)) (robot-in ?r2)))

  (:action open-drawer
    :parameters (?c - chest)
    :precondition (and (at ?c) (hand-empty) (not (drawer-open ?c)))
    :effect (drawer-open ?c))

  (:action open-door
    :parameters (?d - door ?r - room)
    :precondition (and (at ?d) (robot-in ?r) (opens-from ?d ?r) (hand-empty) (not (open ?d)))
    :effect (open ?d))

  ; A closed door is in nobody's way.
  (:action close-door
    :parameters (?d - door ?r - room)
    :precondition (and (at ?d) (robot-in ?r) (closes-from ?d ?r) (hand-empty) (open ?d))
    :effect (and (not (open ?d)) (forall (?t - place) (not (blocks ?d ?t)))))

  (:action pick
    :parameters (?i - item ?p - place)
    :precondition (and (at ?p) (hand-empty)
                       (or (on ?i ?p) (and (in ?i ?p) (drawer-open ?p))))
    :effect (and (holding ?i) (not (hand-empty)) (not (on ?i ?p)) (not (in ?i ?p))))

  (:action place
    :parameters (?i - item ?s - surface)
    :precondition (and (at ?s) (holding ?i))
    :effect (and (on ?i ?s) (hand-empty) (not (holding ?i))))

  (:action erase
    :parameters (?b - board ?i - eraser)
    :precondition (and (at ?b) (holding ?i))
    :effect (erased ?b)))
