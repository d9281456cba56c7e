MODULE InterruptRuntimeErrorArea
    ! IError sees the interpreter's own run-time errors that an ERROR handler takes: a warning
    ! in the domain PROGRAM_ERR numbered with the ERRNO. The program's own error numbers
    ! (RAISE 1-90) are not logged.
    VAR intnum programWarnings;

    PROC main()
        VAR num zero := 0;
        VAR num x;
        VAR num arr{2};
        CONNECT programWarnings WITH OnProgramWarning;
        IError PROGRAM_ERR, TYPE_WARN, programWarnings;
        x := 1 / zero;
        TPWrite "after ERR_DIVZERO";
        x := arr{3};
        TPWrite "after ERR_OUTOFBND";
        RAISE 7;
        TPWrite "after RAISE 7";
    ERROR
        TPWrite "handler takes ERRNO " \Num:=ERRNO;
        TRYNEXT;
    ENDPROC

    TRAP OnProgramWarning
        VAR trapdata ev;
        VAR errdomain domain;
        VAR num id;
        VAR errtype kind;
        VAR string title;
        VAR string reason;
        GetTrapData ev;
        ReadErrData ev, domain, id, kind \Title:=title \Str1:=reason;
        TPWrite "OnProgramWarning: " + title;
        TPWrite "  id is the ERRNO: " \Bool:=id = ERR_DIVZERO OR id = ERR_OUTOFBND;
        TPWrite "  PROGRAM_ERR: " \Bool:=domain = PROGRAM_ERR;
        TPWrite "  TYPE_WARN: " \Bool:=kind = TYPE_WARN;
        TPWrite "  " + reason;
    ENDTRAP
ENDMODULE
