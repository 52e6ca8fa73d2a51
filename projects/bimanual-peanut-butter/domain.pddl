; Two arms make a peanut-butter sandwich (the paper's bimanual experiment,
; §V): one hand holds the jar while the other opens it, then takes the
; knife, scoops and spreads. Which hand does what is the planner's choice:
; actions name the hand, and the hands are the robot's end effectors.
(define (domain peanut-butter)
  (:requirements :strips :typing :negative-preconditions :existential-preconditions)
  (:types hand item - object
          jar knife bread - item)
  (:predicates
    (free ?h - hand)
    (holding ?h - hand ?i - item)
    (on-table ?i - item)
    (jar-open ?j - jar)
    (loaded ?k - knife)
    (spread ?b - bread))

  (:action grasp
    :parameters (?h - hand ?i - item)
    :precondition (and (free ?h) (on-table ?i))
    :effect (and (holding ?h ?i) (not (free ?h)) (not (on-table ?i))))

  ; Twisting the lid off needs the jar held by the other hand.
  (:action open-jar
    :parameters (?h - hand ?j - jar)
    :precondition (and (free ?h) (not (jar-open ?j)) (exists (?o - hand) (holding ?o ?j)))
    :effect (jar-open ?j))

  (:action scoop
    :parameters (?h - hand ?k - knife ?j - jar)
    :precondition (and (holding ?h ?k) (jar-open ?j) (exists (?o - hand) (holding ?o ?j)))
    :effect (loaded ?k))

  (:action spread
    :parameters (?h - hand ?k - knife ?b - bread)
    :precondition (and (holding ?h ?k) (loaded ?k) (on-table ?b))
    :effect (and (spread ?b) (not (loaded ?k)))))
