MODULE IoArea
    VAR bool late;
    VAR clock c;

    PROC main()
        ClkStart c;
        Set do1;
        TPWrite "do1=" \Num:=DOutput(do1);
        Reset do1;
        TPWrite "do1=" \Num:=do1;
        SetDO \SDelay:=0.5, do2, 1;
        TPWrite "do2 before delay=" \Num:=DOutput(do2);
        WaitDO do2, 1;
        TPWrite "do2 set at " \Num:=ClkRead(c);
        PulseDO \PLength:=0.3, do3;
        TPWrite "pulse high=" \Num:=DOutput(do3);
        WaitDO do3, 0;
        TPWrite "pulse over at " \Num:=ClkRead(c);
        WaitDI diPartPresent, 1;
        TPWrite "part present at " \Num:=ClkRead(c);
        WaitDI diPartPresent, 0 \MaxTime:=1 \TimeFlag:=late;
        TPWrite "timed out: " \Bool:=late;
        TPWrite "at " \Num:=ClkRead(c);
        WaitUntil di1 = 1 AND TestDI(diPartPresent) \MaxTime:=10 \TimeFlag:=late;
        TPWrite "both inputs at " \Num:=ClkRead(c);
        TPWrite "late: " \Bool:=late;
        SetGO go1, 200;
        TPWrite "go1=" \Num:=GOutput(go1);
        TPWrite "gi1=" \Num:=GInput(gi1);
        SetAO ao1, 2.5;
        TPWrite "ao1=" \Num:=AOutput(ao1);
        WaitUntil di1 = 0 \MaxTime:=0.5;
    ERROR
        IF ERRNO = ERR_WAIT_MAXTIME THEN
            TPWrite "WaitUntil timed out at " \Num:=ClkRead(c);
            TRYNEXT;
        ENDIF
    ENDPROC
ENDMODULE
