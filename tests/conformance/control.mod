MODULE ControlArea
    PROC main()
        VAR num i := 0;
        VAR num n := 0;
        VAR string t := "";
        FOR k FROM 1 TO 3 DO
            t := t + NumToStr(k, 0);
        ENDFOR
        FOR k FROM 10 TO 0 STEP -5 DO
            t := t + " " + NumToStr(k, 0);
        ENDFOR
        FOR k FROM 3 TO 1 DO
            t := t + " r" + NumToStr(k, 0);
        ENDFOR
        TPWrite t;
        WHILE i < 5 DO
            i := i + 1;
            IF i = 2 THEN
                n := n + 10;
            ELSEIF i = 3 THEN
                n := n + 100;
            ELSE
                n := n + 1;
            ENDIF
        ENDWHILE
        TPWrite "n=" \Num:=n;
        FOR k FROM 1 TO 6 DO
            TEST k
            CASE 1, 2:
                TPWrite "small " \Num:=k;
            CASE 3:
                TPWrite "three";
            DEFAULT:
                TPWrite "other " \Num:=k;
            ENDTEST
        ENDFOR
        i := 0;
        again:
        i := i + 1;
        IF i < 4 GOTO again;
        TPWrite "goto loop i=" \Num:=i;
        IF i = 4 THEN
            GOTO done;
        ENDIF
        TPWrite "skipped";
        done:
        TPWrite "done";
        IF TRUE AND NOT FALSE XOR FALSE TPWrite "logic ok";
    ENDPROC
ENDMODULE
