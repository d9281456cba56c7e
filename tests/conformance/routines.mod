MODULE RoutinesArea
    VAR num calls := 0;

    PROC main()
        VAR num x := 1;
        VAR num y := 10;
        Change x, y;
        TPWrite "x=" \Num:=x;
        TPWrite "y=" \Num:=y;
        TPWrite "fib(15)=" \Num:=Fib(15);
        Opt;
        Opt \a:=5;
        Opt \b:=6 \flag;
        Outer \a:=7;
        Outer;
        Alt \left;
        Alt \right:=2;
        Named a:=1, b:=2;
        Late "one";
        Late "two";
        TPWrite "calls=" \Num:=calls;
        TPWrite "depth=" \Num:=Depth(50);
        Finish;
        TPWrite "not reached";
    ENDPROC

    PROC Change(num a, INOUT num b)
        ! IN parameters are local copies; INOUT writes through.
        a := a + 100;
        b := b + a;
    ENDPROC

    FUNC num Fib(num n)
        IF n < 2 RETURN n;
        RETURN Fib(n - 1) + Fib(n - 2);
    ENDFUNC

    FUNC num Depth(num n)
        IF n = 0 THEN
            RETURN 0;
        ENDIF
        RETURN 1 + Depth(n - 1);
    ENDFUNC

    PROC Opt(\num a, \num b, \switch flag)
        VAR string t := "Opt:";
        IF Present(a) t := t + " a=" + NumToStr(a, 0);
        IF Present(b) t := t + " b=" + NumToStr(b, 0);
        IF Present(flag) t := t + " flag";
        TPWrite t;
    ENDPROC

    PROC Outer(\num a)
        ! Conditional argument: passed on only when the caller got it.
        Opt \a?a;
    ENDPROC

    PROC Alt(\switch left | num right)
        IF Present(left) TPWrite "Alt left";
        IF Present(right) TPWrite "Alt right=" \Num:=right;
    ENDPROC

    PROC Named(num a, num b)
        TPWrite "Named a=" \Num:=a;
        TPWrite "Named b=" \Num:=b;
    ENDPROC

    PROC Late(string which)
        %"r_" + which%;
    ENDPROC

    PROC r_one()
        calls := calls + 1;
        TPWrite "r_one";
    ENDPROC

    PROC r_two()
        calls := calls + 10;
        TPWrite "r_two";
    ENDPROC

    PROC Finish()
        TPWrite "before EXIT";
        EXIT;
    ENDPROC
ENDMODULE
