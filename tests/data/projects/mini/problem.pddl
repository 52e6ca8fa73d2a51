; project_test fixture problem.
(define (problem mini-1)
  (:domain mini)
  (:objects spot - robot
            table_front - location
            room_a - region
            d1 - door
            e1 - item
            f1 - surface)
  (:init (at spot home) (hand-empty spot) (on e1 f1))
  (:goal (and (open d1) (clean f1) (on e1 f1))))
