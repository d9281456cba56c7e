MODULE TasksSystemArea
    ! Tasks, mechanical units, the system, and the state of the running routine, in a program of
    ! one task (the motion task T_ROB1).
    VAR num tries;

    PROC main()
        VAR num no := -1;
        VAR string name;
        name := GetTaskName(\TaskNo:=no);
        TPWrite "GetTaskName=" + name + " number " \Num:=no;
        no := -1;
        name := GetTaskName(\MecTaskNo:=no);
        TPWrite "GetTaskName \\MecTaskNo=" + name + " number " \Num:=no;
        TPWrite "GetTaskName()=" + GetTaskName();
        TPWrite "TaskRunMec=" \Bool:=TaskRunMec();
        TPWrite "TaskRunRob=" \Bool:=TaskRunRob();
        TPWrite "TaskIsActive=" \Bool:=TaskIsActive("T_ROB1");
        TPWrite "TaskIsExecuting=" \Bool:=TaskIsExecuting("t_rob1");
        TPWrite "GetMecUnitName(ROB_1)=" + GetMecUnitName(ROB_1);
        TPWrite "GetMecUnitName(ROB_ID)=" + GetMecUnitName(ROB_ID);
        TPWrite "IsMechUnitActive(ROB_1)=" \Bool:=IsMechUnitActive(ROB_1);
        TPWrite "IsMechUnitActive(ROB_2)=" \Bool:=IsMechUnitActive(ROB_2);
        TPWrite "SerialNo=" + GetSysInfo(\SerialNo);
        TPWrite "CtrlId=" + GetSysInfo(\CtrlId);
        TPWrite "LanIp=" + GetSysInfo(\LanIp);
        TPWrite "CtrlLang=" + GetSysInfo(\CtrlLang);
        TPWrite "SystemName=" + GetSysInfo(\SystemName);
        TPWrite "RobotType without a robot model=""" + GetSysInfo(\RobotType) + """";
        TPWrite "RunMode is RUN_CONT_CYCLE: " \Bool:=RunMode() = RUN_CONT_CYCLE;
        TPWrite "EventType is EVENT_NONE: " \Bool:=EventType() = EVENT_NONE;
        TPWrite "IsStopStateEvent=" \Bool:=IsStopStateEvent(\PPMoved);
        TPWrite "ExecHandler is HANDLER_NONE: " \Bool:=ExecHandler() = HANDLER_NONE;
        Retrying;
        Undoing;
        TPWrite "TaskIsActive of an unknown task:";
        TPWrite "TaskIsActive=" \Bool:=TaskIsActive("T_ROB9");
        TPWrite "TRYNEXT goes on here";
    ERROR
        TPWrite "error is ERR_TASKNAME: " \Bool:=ERRNO = ERR_TASKNAME;
        TRYNEXT;
    ENDPROC

    ! RETRY until RemainingRetries reaches 0; one more RETRY would be ERR_EXCRTYMAX.
    PROC Retrying()
        VAR num zero := 0;
        tries := tries / zero;
    ERROR
        TPWrite "ExecHandler is HANDLER_ERR: " \Bool:=ExecHandler() = HANDLER_ERR;
        TPWrite "RemainingRetries=" \Num:=RemainingRetries();
        IF RemainingRetries() > 0 THEN
            Incr tries;
            RETRY;
        ENDIF
        TPWrite "no retries left after RETRY times: " \Num:=tries;
    ENDPROC

    ! The error in Inner is handled here, so Inner is aborted and its UNDO handler runs.
    PROC Undoing()
        Inner;
    ERROR
        TPWrite "Undoing handled the error of Inner";
    ENDPROC

    PROC Inner()
        VAR num zero := 0;
        VAR num x;
        x := 1 / zero;
    UNDO
        TPWrite "ExecHandler in UNDO is HANDLER_UNDO: " \Bool:=ExecHandler() = HANDLER_UNDO;
    ENDPROC
ENDMODULE
