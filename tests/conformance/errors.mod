MODULE ErrorsArea
    VAR num divisor := 0;
    VAR errnum ERR_MINE := -1;
    VAR num tries := 0;
    VAR num arr{3} := [1, 2, 3];

    PROC main()
        BookErrNo ERR_MINE;
        TPWrite "retry: " \Num:=Divide(10);
        TPWrite "trynext: " \Num:=Skip();
        Caller;
        Limited;
        TPWrite "filtered: " \Num:=Filtered(5);
        OutOfBounds;
        TPWrite "long: " \Num:=TooLong();
        TPWrite "errno after handlers: " \Bool:=ERRNO = ERR_STRTOOLNG;
    ENDPROC

    FUNC num Divide(num x)
        RETURN x / divisor;
    ERROR
        IF ERRNO = ERR_DIVZERO THEN
            TPWrite "division by zero, fixing the divisor";
            divisor := 2;
            RETRY;
        ENDIF
    ENDFUNC

    FUNC num Skip()
        VAR num r := 1;
        r := r / 0;
        r := r + 41;
        RETURN r;
    ERROR
        TRYNEXT;
    ENDFUNC

    PROC Caller()
        Raiser;
        TPWrite "not reached";
    ERROR
        IF ERRNO = ERR_MINE THEN
            TPWrite "caught the booked error in the caller";
        ENDIF
    ENDPROC

    PROC Raiser()
        RAISE ERR_MINE;
    ERROR
        TPWrite "Raiser passes it on";
        RAISE;
    ENDPROC

    PROC Limited()
        Retrier;
    ERROR
        IF ERRNO = ERR_EXCRTYMAX TPWrite "handler runs before ERR_EXCRTYMAX: " \Num:=tries;
    ENDPROC

    PROC Retrier()
        RAISE 7;
    ERROR
        tries := tries + 1;
        RETRY;
    ENDPROC

    FUNC num Filtered(num x)
        RETURN x / 0;
    ERROR (ERR_DIVZERO)
        RETURN -1;
    ENDFUNC

    PROC OutOfBounds()
        VAR num i := 4;
        TPWrite "element " \Num:=arr{i};
    ERROR
        IF ERRNO = ERR_OUTOFBND THEN
            i := 3;
            RETRY;
        ENDIF
    ENDPROC

    FUNC num TooLong()
        VAR string s := "0123456789012345678901234567890123456789";
        s := s + s + s;
        RETURN StrLen(s);
    ERROR
        RETURN -80;
    ENDFUNC
ENDMODULE
