MODULE ClocksArea
    VAR clock c1;
    VAR clock c2;

    PROC main()
        ClkReset c1;
        ClkStart c1;
        WaitTime 1.5;
        TPWrite "running 1.5 s: " \Num:=ClkRead(c1);
        ClkStop c1;
        WaitTime 2;
        TPWrite "stopped, still: " \Num:=ClkRead(c1);
        ClkStart c1;
        WaitTime 0.25;
        TPWrite "restarted: " \Num:=ClkRead(c1);
        ClkStart c2;
        WaitTime 0.0004567;
        TPWrite "ms resolution: " \Num:=ClkRead(c2);
        TPWrite "HighRes: " \Num:=ClkRead(c2 \HighRes);
        ClkReset c1;
        TPWrite "reset: " \Num:=ClkRead(c1);
        WaitTime 3600;
        TPWrite "after an hour: " + CTime();
        TPWrite "hour " \Num:=GetTime(\Hour);
        TPWrite "min " \Num:=GetTime(\Min);
        TPWrite "sec " \Num:=GetTime(\Sec);
    ENDPROC
ENDMODULE
