; expect: 2:10: unexpected character 0x01
(define (domain d))
