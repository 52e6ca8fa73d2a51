; expect: 5:3: durative actions (`:durative-action`) are not supported
(define (domain d)
  (:requirements :strips)
  (:predicates (p))
  (:durative-action a :parameters () :duration (= ?duration 1)
    :condition (at start (p)) :effect (at end (not (p)))))
