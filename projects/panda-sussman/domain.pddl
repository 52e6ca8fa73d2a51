; Blocks world with one hand, for the Sussman anomaly. A table is a surface
; that always has room; a block is a surface while nothing stands on it.
(define (domain sussman)
  (:requirements :strips :typing)
  (:types surface - object
          block table - surface)
  (:predicates
    (on ?b - block ?s - surface)
    (clear ?s - surface)
    (holding ?b - block)
    (hand-empty))

  ; Take a clear block off whatever it stands on (unstack or pick up).
  (:action pick
    :parameters (?b - block ?s - surface)
    :precondition (and (on ?b ?s) (clear ?b) (hand-empty))
    :effect (and (holding ?b) (not (hand-empty)) (not (on ?b ?s)) (not (clear ?b)) (clear ?s)))

  ; Put the held block down on the table.
  (:action place
    :parameters (?b - block ?t - table)
    :precondition (holding ?b)
    :effect (and (on ?b ?t) (clear ?b) (hand-empty) (not (holding ?b))))

  ; Put the held block on a clear block.
  (:action stack
    :parameters (?b - block ?c - block)
    :precondition (and (holding ?b) (clear ?c))
    :effect (and (on ?b ?c) (clear ?b) (hand-empty) (not (holding ?b)) (not (clear ?c)))))
