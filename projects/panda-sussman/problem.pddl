; The Sussman anomaly: c on a, a and b on the table; build a on b on c.
; Achieving either goal fact first and then the other undoes the first, so
; the two subgoals must be interleaved.
(define (problem sussman-anomaly)
  (:domain sussman)
  (:objects a b c - block table - table)
  (:init (on c a) (on a table) (on b table) (clear c) (clear b) (hand-empty))
  (:goal (and (on a b) (on b c))))
