; expect: 1:1: expected `(define (domain NAME) ...)`, found an empty file
