MODULE UnhandledArea
    PROC main()
        TPWrite "start";
        Level1 0;
        TPWrite "not reached";
    ENDPROC

    PROC Level1(num d)
        Level2 d;
    ENDPROC

    PROC Level2(num d)
        VAR num r;
        r := 1 / d;
    ENDPROC
ENDMODULE
