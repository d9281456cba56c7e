MODULE Recursion
    ! Recursive function calls: the naive Fibonacci number, 2.7 million calls.
    CONST num N := 30;

    FUNC num Fib(num n)
        IF n < 2 THEN
            RETURN n;
        ENDIF
        RETURN Fib(n - 1) + Fib(n - 2);
    ENDFUNC

    PROC main()
        TPWrite "recursion " \Num:=Fib(N);
    ENDPROC
ENDMODULE
