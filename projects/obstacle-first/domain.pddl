; Pick and place with obstructions. The domain knows what an obstruction
; means, not where one is: nothing can be picked while something blocks it,
; and an object that is picked up blocks nothing any more. No action adds
; `blocks` and the problem does not assert it; the TASP loop adds
; (blocks ?obstacle ?target) when a refinement fails because of an object,
; and replans.
(define (domain obstacle-first)
  (:requirements :strips :typing :negative-preconditions :universal-preconditions
                 :conditional-effects)
  (:types item surface - object)
  (:predicates
    (on ?i - item ?s - surface)
    (holding ?i - item)
    (hand-empty)
    (blocks ?obstacle - item ?target - item))

  (:action pick
    :parameters (?i - item ?s - surface)
    :precondition (and (on ?i ?s) (hand-empty)
                       (forall (?o - item) (not (blocks ?o ?i))))
    :effect (and (holding ?i) (not (hand-empty)) (not (on ?i ?s))
                 (forall (?t - item) (not (blocks ?i ?t)))))

  (:action place
    :parameters (?i - item ?s - surface)
    :precondition (holding ?i)
    :effect (and (on ?i ?s) (hand-empty) (not (holding ?i)))))
