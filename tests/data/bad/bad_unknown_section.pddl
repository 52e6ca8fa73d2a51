; expect: 4:4: unknown domain section `:predicate`
(define (domain d)
  (:requirements :strips)
  (:predicate (p)))
