MODULE TpArea
    PROC main()
        VAR num answer;
        VAR dnum big;
        VAR num key;
        VAR errnum flag;
        TPErase;
        TPReadNum answer, "How many parts?";
        TPWrite "parts=" \Num:=answer;
        TPReadDnum big, "Serial number?";
        TPWrite "serial=" \Dnum:=big;
        TPReadFK key, "Continue?", "Yes", "No", stEmpty, stEmpty, "Abort";
        TPWrite "key=" \Num:=key;
        TPReadFK key, "Quick answer?", "A", "B", stEmpty, stEmpty, stEmpty \MaxTime:=5 \BreakFlag:=flag;
        TPWrite "timed out: " \Bool:=flag = ERR_TP_MAXTIME;
        AskStrict;
        TPWrite "done";
    ENDPROC

    PROC AskStrict()
        VAR num n;
        TPReadNum n, "Answer within 2 s" \MaxTime:=2;
        TPWrite "got " \Num:=n;
    ERROR
        IF ERRNO = ERR_TP_MAXTIME THEN
            TPWrite "no answer within 2 s";
            TRYNEXT;
        ENDIF
    ENDPROC
ENDMODULE
